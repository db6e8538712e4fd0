# Strict mesh file parsing, plain C++ (no VTK): a file is read once, as a regular file, into
# memory; the parsers check every count against the bytes that are there before they allocate,
# every number and index as they read it, and refuse what is left over. The VTK readers
# (vtkOFFReader, vtkMeshFileReader) are built on them, and so are the fuzzers.
meshskeleton_add_core_library(IO
  SOURCES MeshFile.cxx TextLines.cxx OFFParser.cxx OBJParser.cxx PLYParser.cxx STLParser.cxx
    LegacyVTKCheck.cxx MeshFileParser.cxx OutputFile.cxx)
