      <DoubleVectorProperty name="FeatureNeighborhoodFraction"
                            command="SetFeatureNeighborhoodFraction"
                            number_of_elements="1"
                            default_values="@FeatureNeighborhoodFraction@">
        <DoubleRangeDomain name="range"
                           min="@FeatureNeighborhoodFractionMinValue@"
                           max="@FeatureNeighborhoodFractionMaxValue@" />
        <Documentation>
          Feature points: radius of the neighborhood in which a feature point is the largest
          geodesic sum, as a fraction of the largest geodesic distance. Smaller values find more,
          smaller branches.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumProminence"
                            command="SetMinimumProminence"
                            number_of_elements="1"
                            default_values="@MinimumProminence@"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range"
                           min="@MinimumProminenceMinValue@"
                           max="@MinimumProminenceMaxValue@" />
        <Documentation>
          Feature points: least prominence of a geodesic-sum maximum over its neighborhood,
          relative to the range of the sums; weaker maxima are not feature points.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FineFeatures"
                         command="SetFineFeatures"
                         number_of_elements="1"
                         default_values="@FineFeatures@">
        <BooleanDomain name="bool" />
        <Documentation>
          Feature points: use a 0.04 neighborhood instead, to find small features such as ears that
          larger neighbors mask (the paper's section 6).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MirrorMethod"
                         command="SetMirrorMethod"
                         number_of_elements="1"
                         default_values="@MirrorMethod@"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Inversion" />
          <Entry value="1" text="Flipping" />
        </EnumerationDomain>
        <Documentation>
          How the core is found. Flipping (default: r to 2R - r, with the separation of feature
          points that share a piece) finds the limbs of real meshes (Princeton mean Rand index
          error 0.17, CGAL man 5 feature points). Inversion (r to R^2 / r) is the paper's spherical
          mirroring (0.45, man 1).
        </Documentation>
      </IntVectorProperty>
