      <IntVectorProperty name="MinimumComponentVertices"
                         command="SetMinimumComponentVertices"
                         number_of_elements="1"
                         default_values="@MinimumComponentVertices@"
                         panel_visibility="advanced">
        <IntRangeDomain name="range"
                        min="@MinimumComponentVerticesMinValue@"
                        max="@MinimumComponentVerticesMaxValue@" />
        <Documentation>
          Connected components with fewer vertices are skipped with a warning (their SegmentId is
          -1).
        </Documentation>
      </IntVectorProperty>
