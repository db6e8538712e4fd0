      <IntVectorProperty name="RefineBoundaries"
                         command="SetRefineBoundaries"
                         number_of_elements="1"
                         default_values="@RefineBoundaries@">
        <BooleanDomain name="bool" />
        <Documentation>
          Move each connecting ring to a minimum cut on dihedral-angle capacities in a band around
          it, so that it follows the concave crease where the branch meets the core instead of the
          jagged boundary of the mirror hull (Katz and Tal 2003). A branch whose cut would break the
          segmentation (branch or core in pieces, several rings) keeps its ring.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RefinementBandWidth"
                            command="SetRefinementBandWidth"
                            number_of_elements="1"
                            default_values="@RefinementBandWidth@"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range"
                           min="@RefinementBandWidthMinValue@"
                           max="@RefinementBandWidthMaxValue@" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="RefineBoundaries" value="1" />
        </Hints>
        <Documentation>
          Boundary refinement: half-width of the band around each ring, as a fraction of the ring's
          radius (mean distance of its vertices from their centroid).
        </Documentation>
      </DoubleVectorProperty>
