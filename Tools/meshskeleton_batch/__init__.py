"""The parts of mesh-skeleton-batch: the collection of meshes, one mesh in a child process, the
distribution of meshes over MPI ranks, the progress display, the summary and the contact sheet."""
