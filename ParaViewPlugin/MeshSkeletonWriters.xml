<ServerManagerConfiguration>
  <!-- The skeleton in the formats other tools read, in File > Save Data: SWC, TGF, and a JSON or
       CSV node/edge list. Each takes the Skeleton output of Mesh Skeleton or Node Ring Skeleton
       (lines with Radius, NodeType, SegmentId, ComponentId and BranchId). -->
  <ProxyGroup name="writers">
    <WriterProxy name="MeshSkeletonSWCWriter" class="vtkSkeletonSWCWriter"
                 label="SWC Skeleton Writer">
      <Documentation short_help="Writes a skeleton as SWC (NEURON, navis, skeletor).">
        One line per skeleton point: id type x y z radius parent. Each connected piece is one
        tree rooted (type 1) at the center of its core; the radius is the point array Radius.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" panel_visibility="never">
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            panel_visibility="never">
        <Documentation>The SWC file to write.</Documentation>
      </StringVectorProperty>
      <Hints>
        <WriterFactory extensions="swc" file_description="SWC skeleton (MeshSkeleton)" />
      </Hints>
    </WriterProxy>
    <WriterProxy name="MeshSkeletonTGFWriter" class="vtkSkeletonTGFWriter"
                 label="TGF Skeleton Writer">
      <Documentation short_help="Writes a skeleton as TGF joints and bones (libigl, rigs).">
        One line per joint (index x y z), a line #, then one line per bone (parent child 1 0 0),
        pointing away from the center of the core.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" panel_visibility="never">
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            panel_visibility="never">
        <Documentation>The TGF file to write.</Documentation>
      </StringVectorProperty>
      <Hints>
        <WriterFactory extensions="tgf" file_description="TGF skeleton (MeshSkeleton)" />
      </Hints>
    </WriterProxy>
    <WriterProxy name="MeshSkeletonGraphWriter" class="vtkSkeletonGraphWriter"
                 label="Skeleton Graph Writer">
      <Documentation short_help="Writes a skeleton as a node/edge list (JSON node-link or CSV).">
        Nodes with position, radius, node type, segment and component; edges with branch and
        length. A .json file is networkx's node-link layout; a .csv file holds the nodes and the
        file beside it ending in -edges.csv the edges.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" panel_visibility="never">
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            panel_visibility="never">
        <Documentation>The .json or .csv file to write.</Documentation>
      </StringVectorProperty>
      <Hints>
        <WriterFactory extensions="json csv"
                       file_description="Skeleton graph, JSON or CSV (MeshSkeleton)" />
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
