      <DoubleVectorProperty name="HeatAccuracyTolerance"
                            command="SetHeatAccuracyTolerance"
                            number_of_elements="1"
                            default_values="@HeatAccuracyTolerance@"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range"
                           min="@HeatAccuracyToleranceMinValue@"
                           max="@HeatAccuracyToleranceMaxValue@" />
        <Documentation>
          With the Heat method: a warning when its distances from vertex Random Seed mod N deviate
          from Fast Marching's by more than this mean relative deviation. Heat can be 4-7% off on
          meshes with long thin triangles (decimated or CAD-like meshes), where Fast Marching
          should be chosen, and is within 3% on regular ones. 0 never checks.
        </Documentation>
      </DoubleVectorProperty>
