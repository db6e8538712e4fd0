      <IntVectorProperty name="NumberOfNodeRings"
                         command="SetNumberOfNodeRings"
                         number_of_elements="1"
                         default_values="@NumberOfNodeRings@">
        <IntRangeDomain name="range"
                        min="@NumberOfNodeRingsMinValue@"
                        max="@NumberOfNodeRingsMaxValue@" />
        <Documentation>
          Node rings per branch, from its feature point to its connecting ring (default
          @NumberOfNodeRings@; the paper uses 20 to 30). Their centers are the points of the
          branch's skeleton.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NodeRingMethod"
                         command="SetNodeRingMethod"
                         number_of_elements="1"
                         default_values="@NodeRingMethod@"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Vertex Bands" />
          <Entry value="1" text="Iso-Contours" />
          <Entry value="2" text="Loop-Blended Contours" />
        </EnumerationDomain>
        <Documentation>
          How node rings are built: Loop-Blended Contours (default) cuts iso-lines of the geodesic
          distance from the feature point blended with the distance from the connecting ring, so
          that the rings reach a connecting ring tilted across its limb; Iso-Contours cuts
          iso-lines of the distance from the feature point alone, which stop at the connecting
          ring's nearest point; Vertex Bands takes the paper's sets of vertices in a distance band.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RingsFromMainTip"
                         command="SetRingsFromMainTip"
                         number_of_elements="1"
                         default_values="@RingsFromMainTip@"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          When a branch's feature point lies on a small appendage of the branch, measure its node
          rings from the top of the branch's largest part instead (default on). Climbing the
          distance from the connecting ring, the feature point's part is kept while it has at
          least a quarter of the largest part's area at a fork. Why: a head's feature point can be
          the mouth in one pose and an ear in the other, and its skeleton then follows it.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RoundCoreAxisRatio"
                            command="SetRoundCoreAxisRatio"
                            number_of_elements="1"
                            default_values="@RoundCoreAxisRatio@"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range"
                           min="@RoundCoreAxisRatioMinValue@"
                           max="@RoundCoreAxisRatioMaxValue@" />
        <Documentation>
          A core whose longest principal axis (area-weighted) is less than this times the second
          is round: its skeleton is its center, where all branches meet. The default,
          @RoundCoreAxisRatio@, takes spherical bodies (1.01-1.03) and keeps a curve for elongated
          ones (1.2 and more); 1 always fits a curve.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="KeepInside"
                         command="SetKeepInside"
                         number_of_elements="1"
                         default_values="@KeepInside@">
        <BooleanDomain name="bool" />
        <Documentation>
          Move ring centers and core points that fall outside the mesh to the center of the largest
          inscribed ball in their ring's plane, so that the skeleton stays inside. A branch whose
          feature point lies in a cavity (an open mouth) starts at its first rings that enclose
          the solid.
        </Documentation>
      </IntVectorProperty>
