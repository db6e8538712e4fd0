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
  </ProxyGroup>
</ServerManagerConfiguration>
