      <DoubleVectorProperty name="MergeTolerance"
                            command="SetMergeTolerance"
                            number_of_elements="1"
                            default_values="@MergeTolerance@"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range"
                           min="@MergeToleranceMinValue@"
                           max="@MergeToleranceMaxValue@" />
        <Documentation>
          Points closer than this fraction of the bounding-box diagonal are merged; 0
          merges only exactly coincident points.
        </Documentation>
      </DoubleVectorProperty>
