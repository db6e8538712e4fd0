# The skeleton as the files other tools read: SWC (neuroscience), TGF (libigl, rigs), a JSON or
# CSV node/edge list (graph analysis). Plain text from a plain graph; no mesh stage needed.
meshskeleton_add_core_library(Export
  SOURCES SkeletonGraph.cxx NumberText.cxx SWCFormat.cxx TGFFormat.cxx GraphJSONFormat.cxx
    GraphCSVFormat.cxx)
