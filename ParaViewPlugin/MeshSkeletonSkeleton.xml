<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="MeshSkeletonProminentSegmentation" class="vtkProminentSegmentation"
                 label="Prominent Segmentation">
      <Documentation
        short_help="Segments a closed mesh into a core and one prominent branch per feature point."
        long_help="Feature points are the geodesic-sum maxima on the convex hull of the MDS embedding; the core is what stays on the hull after spherical mirroring; each other piece with a feature point is a branch, bounded by its connecting ring.">
        The segmentation stage of the skeleton (the paper's sections 4 and 5.1). The input is the
        output of MDS Embedding (its OriginalCoordinates are used for the output and the
        geodesics, and the landmark distance rows are recomputed on them from its LandmarkIds) or a
        plain triangle mesh, for which the geodesics and the embedding are computed here with the
        MDS parameters. The first output is the mesh in original coordinates with the point arrays
        SegmentId (0 core, 1..k branches), FeaturePoint, ConnectingRing and GeodesicSum and the
        cell array SegmentId, coloured by SegmentId; the second holds the feature points with
        PointId, SegmentId and GeodesicSum. Field data NumberOfFeaturePoints, NumberOfBranches and
        the seconds of each step. Each connected component is segmented on its own.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The output of MDS Embedding, or a triangle mesh (apply Mesh Preparation first).</Documentation>
      </InputProperty>
      <IntVectorProperty name="GeodesicMethod"
                         command="SetGeodesicMethod"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Dijkstra" />
          <Entry value="1" text="Heat" />
          <Entry value="2" text="Exact" />
          <Entry value="3" text="Fast Marching" />
        </EnumerationDomain>
        <Documentation>
          How geodesic distances are computed in every stage. Heat (default) is fast and the most
          pose-invariant; Exact is exact on the polyhedral surface but several times slower;
          Dijkstra follows edges and depends on the triangulation.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="HeatAccuracyTolerance"
                            command="SetHeatAccuracyTolerance"
                            number_of_elements="1"
                            default_values="0.05"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          With the Heat method: a warning when its distances from vertex Random Seed mod N deviate
          from Fast Marching's by more than this mean relative deviation. Heat can be 4-7% off on
          meshes with long thin triangles (decimated or CAD-like meshes), where Fast Marching
          should be chosen, and is within 3% on regular ones. 0 never checks.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfLandmarks"
                         command="SetNumberOfLandmarks"
                         number_of_elements="1"
                         default_values="64">
        <IntRangeDomain name="range" min="4" max="4096" />
        <Documentation>
          Plain-mesh input: landmarks of the MDS embedding, whose geodesic rows also give the
          geodesic sums (default 64). For an MDS Embedding input without LandmarkIds, the number of
          farthest-point landmarks of the geodesic sums.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfStressIterations"
                         command="SetNumberOfStressIterations"
                         number_of_elements="1"
                         default_values="40">
        <IntRangeDomain name="range" min="0" max="1000" />
        <Documentation>
          Plain-mesh input: stress-majorisation iterations of the MDS embedding (the paper uses 30
          to 50). Unused for an MDS Embedding input.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RandomSeed"
                         command="SetRandomSeed"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="2147483647" />
        <Documentation>
          Chooses the first landmark of each component; the same seed gives the same result.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FeatureNeighborhoodFraction"
                            command="SetFeatureNeighborhoodFraction"
                            number_of_elements="1"
                            default_values="0.1">
        <DoubleRangeDomain name="range" min="0.005" max="0.5" />
        <Documentation>
          Feature points: radius of the neighbourhood in which a feature point is the largest
          geodesic sum, as a fraction of the largest geodesic distance. Smaller values find more,
          smaller branches.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumProminence"
                            command="SetMinimumProminence"
                            number_of_elements="1"
                            default_values="0.05"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          Feature points: least prominence of a geodesic-sum maximum over its neighbourhood,
          relative to the range of the sums; weaker maxima are not feature points.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FineFeatures"
                         command="SetFineFeatures"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Feature points: use a 0.04 neighbourhood instead, to find small features such as ears that
          larger neighbours mask (the paper's section 6).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MirrorMethod"
                         command="SetMirrorMethod"
                         number_of_elements="1"
                         default_values="1"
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
      <IntVectorProperty name="RefineBoundaries"
                         command="SetRefineBoundaries"
                         number_of_elements="1"
                         default_values="0">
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
                            default_values="2"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.05" max="4" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="RefineBoundaries" value="1" />
        </Hints>
        <Documentation>
          Boundary refinement: half-width of the band around each ring, as a fraction of the ring's
          radius (mean distance of its vertices from their centroid).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MinimumComponentVertices"
                         command="SetMinimumComponentVertices"
                         number_of_elements="1"
                         default_values="50"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="4" max="2147483647" />
        <Documentation>
          Connected components with fewer vertices are skipped with a warning (their SegmentId is
          -1).
        </Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Geodesics and Embedding">
        <Property name="GeodesicMethod" />
        <Property name="HeatAccuracyTolerance" />
        <Property name="NumberOfLandmarks" />
        <Property name="NumberOfStressIterations" />
        <Property name="RandomSeed" />
      </PropertyGroup>
      <PropertyGroup label="Feature Points">
        <Property name="FeatureNeighborhoodFraction" />
        <Property name="MinimumProminence" />
        <Property name="FineFeatures" />
        <Property name="MirrorMethod" />
      </PropertyGroup>
      <PropertyGroup label="Boundary Refinement">
        <Property name="RefineBoundaries" />
        <Property name="RefinementBandWidth" />
      </PropertyGroup>
      <PropertyGroup label="Components">
        <Property name="MinimumComponentVertices" />
      </PropertyGroup>
      <OutputPort name="Segmented Mesh" index="0" />
      <OutputPort name="Feature Points" index="1" />
      <Hints>
        <RepresentationType view="RenderView" type="Points" port="1" />
        <RepresentationType view="RenderView" type="Surface" port="0" />
        <ShowInMenu category="Skeleton" />
      </Hints>
    </SourceProxy>
    <SourceProxy name="MeshSkeletonNodeRingSkeleton" class="vtkNodeRingSkeleton"
                 label="Node Ring Skeleton">
      <Documentation
        short_help="Curve skeleton of a segmented mesh from node rings along its branches."
        long_help="Each branch gets rings of equal geodesic distance from its feature point, whose centres form its skeleton; the core gets a principal curve; the curves are joined into one tree.">
        The skeleton stage (the paper's sections 5.2 and 5.3). The input is a segmented mesh as
        Prominent Segmentation writes it: point arrays SegmentId, FeaturePoint and, optionally,
        ConnectingRing and GeodesicSum. The output is the skeleton as polylines with the point
        arrays Radius (local thickness), SegmentId, NodeType (0 interior, 1 end, 2 junction) and
        ComponentId, the cell array BranchId, and field data InsideFraction (samples of the
        skeleton inside the mesh), NumberOfBranches, NumberOfPointsMovedInside,
        NumberOfCavityRings, NumberOfMovedRingSources and SkeletonSeconds.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A segmented triangle mesh (the first output of Prominent Segmentation).</Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfNodeRings"
                         command="SetNumberOfNodeRings"
                         number_of_elements="1"
                         default_values="25">
        <IntRangeDomain name="range" min="2" max="200" />
        <Documentation>
          Node rings per branch, from its feature point to its connecting ring (the paper uses 20 to
          30). Their centres are the points of the branch's skeleton.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NodeRingMethod"
                         command="SetNodeRingMethod"
                         number_of_elements="1"
                         default_values="2"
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
                         default_values="1"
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
                            default_values="1.15"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="10" />
        <Documentation>
          A core whose longest principal axis (area-weighted) is less than this times the second
          is round: its skeleton is its centre, where all branches meet. 1.15 (default) takes
          spherical bodies (1.01-1.03) and keeps a curve for elongated ones (1.2 and more); 1
          always fits a curve.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="KeepInside"
                         command="SetKeepInside"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Move ring centres and core points that fall outside the mesh to the centre of the largest
          inscribed ball in their ring's plane, so that the skeleton stays inside. A branch whose
          feature point lies in a cavity (an open mouth) starts at its first rings that enclose
          the solid.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GeodesicMethod"
                         command="SetGeodesicMethod"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Dijkstra" />
          <Entry value="1" text="Heat" />
          <Entry value="2" text="Exact" />
          <Entry value="3" text="Fast Marching" />
        </EnumerationDomain>
        <Documentation>
          Geodesic method of the distances from each feature point inside its branch, whose level
          sets are the node rings. Heat (default) gives smooth rings and falls back to Dijkstra with
          a warning when its set-up fails.
        </Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Node Rings">
        <Property name="NumberOfNodeRings" />
        <Property name="NodeRingMethod" />
        <Property name="RingsFromMainTip" />
        <Property name="GeodesicMethod" />
      </PropertyGroup>
      <PropertyGroup label="Skeleton">
        <Property name="RoundCoreAxisRatio" />
        <Property name="KeepInside" />
      </PropertyGroup>
      <OutputPort name="Skeleton" index="0" />
      <Hints>
        <RepresentationType view="RenderView" type="Wireframe" />
        <ShowInMenu category="Skeleton" />
      </Hints>
    </SourceProxy>
    <SourceProxy name="MeshSkeletonMeshSkeleton" class="vtkMeshSkeleton" label="Mesh Skeleton">
      <Documentation
        short_help="Curve skeleton of a closed surface mesh in one step (prominent segmentation)."
        long_help="Prepares the mesh, embeds it by MDS of its geodesic distances, segments it into a core and prominent branches, builds node-ring skeletons of the branches and a principal curve of the core, and joins them into one tree.">
        The whole skeleton pipeline in one filter, sharing the work between its stages (one
        geodesic solver, the MDS landmark rows reused for the geodesic sums), on each connected
        component. Outputs: the skeleton (polylines with Radius, SegmentId, NodeType, ComponentId
        and the cell array BranchId; field data with the seconds of each stage,
        NumberOfFeaturePoints, NumberOfBranches, InsideFraction, NumberOfPointsMovedInside,
        NumberOfCavityRings and NumberOfMovedRingSources),
        the segmented mesh (prepared, in original coordinates, with SegmentId, FeaturePoint,
        ConnectingRing, GeodesicSum and ComponentId; coloured by SegmentId) and the feature points
        (PointId, SegmentId, GeodesicSum).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A closed surface mesh (any polygons: it is prepared first).</Documentation>
      </InputProperty>
      <IntVectorProperty name="GeodesicMethod"
                         command="SetGeodesicMethod"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Dijkstra" />
          <Entry value="1" text="Heat" />
          <Entry value="2" text="Exact" />
          <Entry value="3" text="Fast Marching" />
        </EnumerationDomain>
        <Documentation>
          How geodesic distances are computed in every stage. Heat (default) is fast and the most
          pose-invariant; Exact is exact on the polyhedral surface but several times slower;
          Dijkstra follows edges and depends on the triangulation.
        </Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="HeatMaximumVertices"
                            command="SetHeatMaximumVertices"
                            number_of_elements="1"
                            default_values="200000"
                            panel_visibility="advanced">
        <Documentation>
          With the Heat method, a component with more vertices than this is measured with the
          Large Mesh Geodesic Method for the embedding and the segmentation, and with Fast Marching
          for its node rings: the heat set-up grows faster than the mesh (36 s and 3 GB of the
          174 s a 1M-vertex shape took with heat everywhere). 0 never switches.
        </Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="LargeMeshGeodesicMethod"
                         command="SetLargeMeshGeodesicMethod"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Dijkstra" />
          <Entry value="1" text="Heat" />
          <Entry value="2" text="Exact" />
          <Entry value="3" text="Fast Marching" />
        </EnumerationDomain>
        <Documentation>
          The method of the landmark rows above Heat Maximum Vertices (default Dijkstra, the
          cheapest rows; Fast Marching is more accurate at about five times the cost).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="HeatAccuracyTolerance"
                            command="SetHeatAccuracyTolerance"
                            number_of_elements="1"
                            default_values="0.05"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          With the Heat method: a warning when its distances from vertex Random Seed mod N deviate
          from Fast Marching's by more than this mean relative deviation. Heat can be 4-7% off on
          meshes with long thin triangles (decimated or CAD-like meshes), where Fast Marching
          should be chosen, and is within 3% on regular ones. 0 never checks.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfLandmarks"
                         command="SetNumberOfLandmarks"
                         number_of_elements="1"
                         default_values="64">
        <IntRangeDomain name="range" min="4" max="4096" />
        <Documentation>
          MDS embedding: vertices whose geodesic distance rows drive the embedding and give the
          geodesic sums of the feature points, chosen by farthest-point sampling. 64 by default; 128
          for very large meshes.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfStressIterations"
                         command="SetNumberOfStressIterations"
                         number_of_elements="1"
                         default_values="40">
        <IntRangeDomain name="range" min="0" max="1000" />
        <Documentation>
          MDS embedding: stress-majorisation iterations after the initial landmark embedding (the
          paper uses 30 to 50); 0 keeps the initial embedding.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RandomSeed"
                         command="SetRandomSeed"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="2147483647" />
        <Documentation>
          Chooses the first landmark of each component; the same seed gives the same result.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FeatureNeighborhoodFraction"
                            command="SetFeatureNeighborhoodFraction"
                            number_of_elements="1"
                            default_values="0.1">
        <DoubleRangeDomain name="range" min="0.005" max="0.5" />
        <Documentation>
          Feature points: radius of the neighbourhood in which a feature point is the largest
          geodesic sum, as a fraction of the largest geodesic distance. Smaller values find more,
          smaller branches.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumProminence"
                            command="SetMinimumProminence"
                            number_of_elements="1"
                            default_values="0.05"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          Feature points: least prominence of a geodesic-sum maximum over its neighbourhood,
          relative to the range of the sums; weaker maxima are not feature points.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FineFeatures"
                         command="SetFineFeatures"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Feature points: use a 0.04 neighbourhood instead, to find small features such as ears that
          larger neighbours mask (the paper's section 6).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MirrorMethod"
                         command="SetMirrorMethod"
                         number_of_elements="1"
                         default_values="1"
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
      <IntVectorProperty name="RefineBoundaries"
                         command="SetRefineBoundaries"
                         number_of_elements="1"
                         default_values="0">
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
                            default_values="2"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.05" max="4" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="RefineBoundaries" value="1" />
        </Hints>
        <Documentation>
          Boundary refinement: half-width of the band around each ring, as a fraction of the ring's
          radius (mean distance of its vertices from their centroid).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfNodeRings"
                         command="SetNumberOfNodeRings"
                         number_of_elements="1"
                         default_values="25">
        <IntRangeDomain name="range" min="2" max="200" />
        <Documentation>
          Node rings per branch, from its feature point to its connecting ring (the paper uses 20 to
          30). Their centres are the points of the branch's skeleton.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NodeRingMethod"
                         command="SetNodeRingMethod"
                         number_of_elements="1"
                         default_values="2"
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
                         default_values="1"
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
                            default_values="1.15"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="10" />
        <Documentation>
          A core whose longest principal axis (area-weighted) is less than this times the second
          is round: its skeleton is its centre, where all branches meet. 1.15 (default) takes
          spherical bodies (1.01-1.03) and keeps a curve for elongated ones (1.2 and more); 1
          always fits a curve.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="KeepInside"
                         command="SetKeepInside"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Move ring centres and core points that fall outside the mesh to the centre of the largest
          inscribed ball in their ring's plane, so that the skeleton stays inside. A branch whose
          feature point lies in a cavity (an open mouth) starts at its first rings that enclose
          the solid.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MergeTolerance"
                            command="SetMergeTolerance"
                            number_of_elements="1"
                            default_values="0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.1" />
        <Documentation>
          Preparation: points closer than this fraction of the bounding-box diagonal are merged; 0
          merges only exactly coincident points.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MinimumComponentVertices"
                         command="SetMinimumComponentVertices"
                         number_of_elements="1"
                         default_values="50"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="4" max="2147483647" />
        <Documentation>
          Connected components with fewer vertices are skipped with a warning (their SegmentId is
          -1).
        </Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Geodesics and Embedding">
        <Property name="GeodesicMethod" />
        <Property name="HeatMaximumVertices" />
        <Property name="LargeMeshGeodesicMethod" />
        <Property name="HeatAccuracyTolerance" />
        <Property name="NumberOfLandmarks" />
        <Property name="NumberOfStressIterations" />
        <Property name="RandomSeed" />
      </PropertyGroup>
      <PropertyGroup label="Feature Points">
        <Property name="FeatureNeighborhoodFraction" />
        <Property name="MinimumProminence" />
        <Property name="FineFeatures" />
        <Property name="MirrorMethod" />
      </PropertyGroup>
      <PropertyGroup label="Boundary Refinement">
        <Property name="RefineBoundaries" />
        <Property name="RefinementBandWidth" />
      </PropertyGroup>
      <PropertyGroup label="Node Rings">
        <Property name="NumberOfNodeRings" />
        <Property name="NodeRingMethod" />
        <Property name="RingsFromMainTip" />
        <Property name="RoundCoreAxisRatio" />
        <Property name="KeepInside" />
      </PropertyGroup>
      <PropertyGroup label="Preparation">
        <Property name="MergeTolerance" />
        <Property name="MinimumComponentVertices" />
      </PropertyGroup>
      <OutputPort name="Skeleton" index="0" />
      <OutputPort name="Segmented Mesh" index="1" />
      <OutputPort name="Feature Points" index="2" />
      <Hints>
        <RepresentationType view="RenderView" type="Wireframe" port="0" />
        <RepresentationType view="RenderView" type="Surface" port="1" />
        <RepresentationType view="RenderView" type="Points" port="2" />
        <ShowInMenu category="Skeleton" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
