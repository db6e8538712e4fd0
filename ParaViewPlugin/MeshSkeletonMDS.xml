<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="MeshSkeletonMDSEmbedding" class="vtkMDSEmbedding" label="MDS Embedding">
      <Documentation
        short_help="Pose-invariant 3-D embedding of a triangle mesh from its geodesic distances."
        long_help="Moves the vertices so that Euclidean distances approximate geodesic distances on the surface: landmark MDS and stress majorisation (SMACOF). Bent limbs are straightened, so every pose of a shape maps to nearly the same embedding.">
        The first stage of the skeleton's segmentation (the paper's S_MDS). Geodesic distances from
        farthest-point landmarks are embedded by landmark MDS, then refined by stress
        majorisation; small meshes use the full geodesic matrix instead. The output keeps the
        input's triangles and data, with the points at the embedding (in the input's length
        units), the point array OriginalCoordinates, and field data NormalizedStress (before and
        after refinement), LandmarkIds and MDSSeconds. Several connected components are embedded
        one at a time. Mirrored embeddings are flipped back so that normals keep pointing outwards.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A triangle mesh (apply Mesh Preparation first to triangulate and clean).</Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfLandmarks"
                         command="SetNumberOfLandmarks"
                         number_of_elements="1"
                         default_values="64">
        <IntRangeDomain name="range" min="4" max="4096" />
        <Documentation>
          Vertices whose geodesic distance rows drive the embedding, chosen by farthest-point
          sampling. 64 keeps the landmark error well below the residual stress of articulated
          shapes; 128 for very large meshes.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfStressIterations"
                         command="SetNumberOfStressIterations"
                         number_of_elements="1"
                         default_values="40">
        <IntRangeDomain name="range" min="0" max="1000" />
        <Documentation>
          Stress-majorisation iterations after the initial embedding (the paper uses 30 to 50); 0
          keeps the classical landmark embedding.
        </Documentation>
      </IntVectorProperty>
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
          How geodesic distances are computed. Heat (default) is fast and the most pose-invariant
          on the TOSCA pairs; Exact is exact on the polyhedral surface but about ten times slower;
          Dijkstra follows edges and depends on the triangulation.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RandomSeed"
                         command="SetRandomSeed"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="2147483647" />
        <Documentation>
          Chooses the first landmark of each component; the same seed gives the same output.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FullMatrixMaximumVertices"
                         command="SetFullMatrixMaximumVertices"
                         number_of_elements="1"
                         default_values="500"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="10000" />
        <Documentation>
          Components of at most this many vertices are embedded from the full geodesic matrix, as
          in the paper (memory and time grow with the square of the vertex count); larger ones by
          landmarks.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LandmarksPerRound"
                         command="SetLandmarksPerRound"
                         number_of_elements="1"
                         default_values="8"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="64" />
        <Documentation>
          Landmarks chosen per farthest-point round, whose distance rows are computed in parallel.
          1 is exact farthest-point sampling, one row at a time. The result does not depend on the
          number of threads.
        </Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="HeatMaximumVertices"
                            command="SetHeatMaximumVertices"
                            number_of_elements="1"
                            default_values="200000"
                            panel_visibility="advanced">
        <Documentation>
          With the Heat method, components with more vertices than this are measured with the
          Large Mesh Geodesic Method instead: the heat set-up grows faster than the mesh (1.5 s at
          100k vertices, 23-67 s and over 2 GB at 1M). 0 never switches.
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
          The method that replaces Heat above Heat Maximum Vertices. Dijkstra (default) embeds a
          1M-vertex mesh in about half a minute on two cores; Fast Marching has more accurate
          distances at about five times the cost.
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
      <IntVectorProperty name="LandmarkSampling"
                         command="SetLandmarkSampling"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic" />
          <Entry value="1" text="Geodesic Rows" />
          <Entry value="2" text="Edge Graph" />
        </EnumerationDomain>
        <Documentation>
          How the farthest-point landmarks are chosen: on the geodesic rows themselves (default,
          the landmarks Mesh Skeleton chooses), or on the edge graph and then all rows at once in
          parallel (pays with more cores or costly rows); Automatic uses the edge graph from 50,000
          vertices on.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AlignToInput"
                         command="SetAlignToInput"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Move each component's embedding rigidly onto its input points, so that it stays in place
          in the view; otherwise each is centred and components are laid out side by side along x.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Skeleton" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
