<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="MeshSkeletonPreparation" class="vtkMeshPreparation" label="Mesh Preparation">
      <Documentation
        short_help="Cleans a surface into a triangle mesh and reports its topology."
        long_help="Triangulates, merges coincident points, drops degenerate and repeated triangles, and reports components, boundary loops, non-manifold edges and genus.">
        The first stage of the skeleton pipeline. Polygons are triangulated, coincident points
        merged, degenerate and repeated triangles dropped and unused points removed. The output
        carries the point and cell array ComponentId and field data with the number of components,
        boundary loops and non-manifold edges, the Euler characteristic and the genus.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A polygonal surface.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="MergeTolerance"
                            command="SetMergeTolerance"
                            number_of_elements="1"
                            default_values="0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.1" />
        <Documentation>
          Points closer than this fraction of the bounding-box diagonal are merged; 0 merges only
          exactly coincident points.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DegenerateAreaTolerance"
                            command="SetDegenerateAreaTolerance"
                            number_of_elements="1"
                            default_values="1e-14"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.001" />
        <Documentation>
          Triangles with an area below this fraction of the squared bounding-box diagonal are
          dropped.
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Skeleton" />
      </Hints>
    </SourceProxy>
    <SourceProxy name="MeshSkeletonGeodesicDistance" class="vtkMeshGeodesicDistance"
                 label="Geodesic Distance">
      <Documentation
        short_help="Geodesic distance on a triangle mesh from seed vertices."
        long_help="Distance along the surface from the nearest seed, by fast marching, the heat method, exact window propagation or Dijkstra, and shortest paths on the surface to target vertices.">
        Computes the point array GeodesicDistance: the distance along the surface from every
        vertex to the nearest seed. Fast Marching (default) is accurate with no set-up, Heat is
        smooth with one factorisation, Exact is exact on the polyhedral surface (slower on large
        meshes), Dijkstra follows edges (fastest, over-estimates).
        Unreachable vertices get NaN. The second output holds the shortest paths on the surface from
        the seeds to the target vertices, as polylines across the triangles.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A triangle mesh (apply Mesh Preparation first to triangulate and clean).</Documentation>
      </InputProperty>
      <InputProperty name="SeedPoints" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet" />
        </DataTypeDomain>
        <Hints>
          <Optional />
        </Hints>
        <Documentation>Optional: points used as seeds, each snapped to its nearest mesh vertex.</Documentation>
      </InputProperty>
      <IdTypeVectorProperty name="SeedIds"
                            command="AddSeedId"
                            clean_command="RemoveAllSeedIds"
                            repeat_command="1"
                            number_of_elements_per_command="1"
                            use_index="0"
                            number_of_elements="1"
                            default_values="0">
        <Documentation>Point ids of the seed vertices.</Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="Method" command="SetGeodesicMethod" number_of_elements="1" default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Dijkstra" />
          <Entry value="1" text="Heat" />
          <Entry value="2" text="Exact" />
          <Entry value="3" text="Fast Marching" />
        </EnumerationDomain>
        <Documentation>
          Fast Marching (default): fast marching on triangles with point-source updates (no
          factorisation, 0.06% mean error on a 40k sphere, 0.03% at 160k, where it is 26 times
          faster than ParaView's fast marching and 9 times more accurate). Heat: heat method on the
          intrinsic Delaunay Laplacian (0.4% error; one factorisation, then cheap solves). Exact:
          exact polyhedral geodesics (window propagation, slow on large meshes). Dijkstra: along
          edges.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="HeatTimeFactor"
                            command="SetHeatTimeFactor"
                            number_of_elements="1"
                            default_values="1"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="100" />
        <Documentation>
          Heat method: time step as a multiple of the squared mean edge length.
        </Documentation>
      </DoubleVectorProperty>
      <IdTypeVectorProperty name="TargetIds"
                            command="AddTargetId"
                            clean_command="RemoveAllTargetIds"
                            repeat_command="1"
                            number_of_elements_per_command="1"
                            use_index="0"
                            number_of_elements="0"
                            panel_visibility="advanced">
        <Documentation>Point ids whose shortest paths to the seeds go to the second output.</Documentation>
      </IdTypeVectorProperty>
      <OutputPort name="Mesh" index="0" />
      <OutputPort name="Shortest Paths" index="1" />
      <Hints>
        <ShowInMenu category="Skeleton" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
