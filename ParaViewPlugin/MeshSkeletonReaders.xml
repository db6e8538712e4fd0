<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="MeshSkeletonOFFReader" class="vtkOFFReader" label="OFF Mesh Reader">
      <Documentation
        short_help="Reads Object File Format (.off) meshes."
        long_help="Reads Object File Format meshes, as used by the Princeton benchmarks and TOSCA.">
        Reads OFF, COFF, NOFF, CNOFF and STOFF files (colors, normals and texture coordinates are
        ignored), with comments and blank lines anywhere and polygons of any size. Malformed files
        are refused with an error naming the line, and nothing is read.
      </Documentation>
      <StringVectorProperty name="FileName"
                            animateable="0"
                            command="SetFileName"
                            number_of_elements="1"
                            panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The OFF file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="off"
                       file_description="Object File Format mesh (MeshSkeleton)" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
