      <IntVectorProperty name="RandomSeed"
                         command="SetRandomSeed"
                         number_of_elements="1"
                         default_values="@RandomSeed@"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="@RandomSeedMinValue@" max="@RandomSeedMaxValue@" />
        <Documentation>
          Chooses the first landmark of each component; the same seed gives the same result.
        </Documentation>
      </IntVectorProperty>
