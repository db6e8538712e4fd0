// SPDX-License-Identifier: BSD-3-Clause
// vtkOFFReader on good, awkward and broken inputs.
// usage: TestOFFReader DATA_DIR TEMP_DIR SHARED_DATA_DIR
#include "MeshSkeletonTestUtilities.h"
#include "vtkCellArray.h"
#include "vtkErrorMessageObserver.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkOFFReader.h"
#include "vtkPolyData.h"

#include <cmath>
#include <fstream>
#include <iostream>
#include <string>
#include <sys/resource.h>

namespace
{

struct ReadResult
{
  vtkIdType Points = 0;
  vtkIdType Polygons = 0;
  vtkIdType Connectivity = 0;
  std::string Error;
  double FirstPoint[3] = { 0, 0, 0 };
};

ReadResult Read(const std::string& fileName)
{
  vtkNew<vtkOFFReader> reader;
  vtkNew<vtkErrorMessageObserver> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->SetFileName(fileName.c_str());
  reader->Update();
  ReadResult result;
  result.Points = reader->GetOutput()->GetNumberOfPoints();
  result.Polygons = reader->GetOutput()->GetNumberOfPolys();
  result.Connectivity = reader->GetOutput()->GetPolys()->GetNumberOfConnectivityIds();
  result.Error = reader->GetErrorMessage();
  if (result.Points > 0)
  {
    reader->GetOutput()->GetPoint(0, result.FirstPoint);
  }
  return result;
}

long PeakResidentKilobytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

} // namespace

int TestOFFReader(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::cerr << "usage: TestOFFReader DATA_DIR TEMP_DIR\n";
    return EXIT_FAILURE;
  }
  const std::string dataDir = argv[1];
  const std::string tempDir = argv[2];
  meshskeleton::testing::Checker check("TestOFFReader");

  // Good and awkward files.
  {
    const ReadResult cube = Read(dataDir + "/cube-awkward.off");
    check.Equal("cube: points", cube.Points, 8);
    check.Equal("cube: quads", cube.Polygons, 6);
    check.Equal("cube: connectivity", cube.Connectivity, 24);
    check.Near("cube: first x", cube.FirstPoint[0], -0.5, 0.0);
    check.True("cube: no error", cube.Error.empty(), cube.Error);
  }
  {
    const ReadResult coff = Read(dataDir + "/tetrahedron-coff.off");
    check.Equal("COFF with CRLF: points", coff.Points, 4);
    check.Equal("COFF with CRLF: triangles", coff.Polygons, 4);
  }
  auto write = [&tempDir](const std::string& name, const std::string& text)
  {
    const std::string path = tempDir + "/" + name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  };
  {
    const ReadResult nextLine = Read(write("next-line-counts.off",
      "\xEF\xBB\xBFOFF\n# counts on a later line\n\n3 1\n0 0 0\n+1 0 0\n0 1e0 0\n3 0 1 2\n"));
    check.Equal("counts on a later line, BOM, no edge count: points", nextLine.Points, 3);
    check.Equal("counts on a later line: triangles", nextLine.Polygons, 1);
  }
  {
    const ReadResult variant = Read(write("stcnoff.off",
      "STCNOFF\n3 1 0\n0 0 0  0 0 1  1 0 0 1  0 0\n1 0 0  0 0 1  1 0 0 1  1 0\n"
      "0 1 0  0 0 1  1 0 0 1  0 1\n5 0 1 2 1 2\n"));
    check.True("STCNOFF: extra columns ignored, pentagon with repeats read as written",
      variant.Points == 3 && variant.Polygons == 1 && variant.Connectivity == 5, variant.Error);
  }
  {
    const ReadResult hexagon = Read(write("hexagon.off",
      "OFF\n6 1 0\n1 0 0\n0.5 0.866 0\n-0.5 0.866 0\n-1 0 0\n-0.5 -0.866 0\n0.5 -0.866 0\n"
      "6 0 1 2 3 4 5\n"));
    check.Equal("polygon of size 6", hexagon.Connectivity, 6);
  }

  // Broken files: an error naming the problem (and the line, where there is one), no output.
  struct BrokenCase
  {
    const char* Name;
    const char* Text;
    const char* Expected;
  };
  const BrokenCase brokenCases[] = {
    { "empty.off", "", "empty" },
    { "comments-only.off", "# nothing\n\n", "empty" },
    { "not-off.off", "ply\nformat ascii 1.0\n", "not an OFF file" },
    { "four-d.off", "4OFF\n1 0 0\n0 0 0 0\n", "4-dimensional" },
    { "n-d.off", "nOFF\n5\n1 0 0\n0 0 0 0 0\n", "n-dimensional" },
    { "binary.off", "OFF BINARY\n", "binary" },
    { "no-counts.off", "OFF\n", "ends before the vertex and face counts" },
    { "one-count.off", "OFF\n3\n", "line 2: expected the counts" },
    { "negative.off", "OFF\n-3 1 0\n", "line 2: negative" },
    { "fractional.off", "OFF\n3.5 1 0\n", "line 2: the counts '3.5 1' are not integers" },
    { "absurd.off", "OFF\n100000000 200000000 0\n0 0 0\n",
      "the file ends after 1 of 100000000 vertices" },
    { "short-vertices.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n# padding past the size check\n",
      "ends after 2 of 3 vertices" },
    { "short-faces.off",
      "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n# padding past the size check\n",
      "ends after 1 of 2 faces" },
    { "non-numeric.off", "OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n",
      "line 4: vertex coordinate 'x' is not a finite number" },
    { "nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n",
      "line 4: vertex coordinate 'nan' is not a finite number" },
    { "inf.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 -inf 0\n3 0 1 2\n",
      "line 5: vertex coordinate '-inf'" },
    { "two-coordinates.off",
      "OFF\n3 1 0\n0 0\n1 0 0\n0 1 0\n3 0 1 2\n# padding past the size check\n",
      "line 3: vertex 0 has 2 values, not 3" },
    { "index-range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
      "line 6: vertex index 3 is out of range" },
    { "negative-index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n",
      "vertex index -1 is out of range" },
    { "face-size.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n# padding past the size check\n",
      "line 6: a face needs at least 3" },
    { "face-short.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n", "fewer than its size 4" },
    { "face-huge.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n99999999999 0 1 2\n",
      "fewer than its size" },
    { "face-index-text.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 one 2\n",
      "'one' is not an integer" },
  };
  for (const BrokenCase& broken : brokenCases)
  {
    const ReadResult result = Read(write(broken.Name, broken.Text));
    check.True(std::string(broken.Name) + " refused with \"" + broken.Expected + "\"",
      result.Error.find(broken.Expected) != std::string::npos, "got: " + result.Error);
    check.Equal(std::string(broken.Name) + " reads nothing", result.Points, 0);
  }
  {
    const ReadResult badIndex = Read(dataDir + "/bad-index.off");
    check.True("bad-index.off names line 9",
      badIndex.Error.find("line 9: vertex index 4") != std::string::npos, badIndex.Error);
  }
  {
    const ReadResult missing = Read(tempDir + "/does-not-exist.off");
    check.True(
      "missing file", missing.Error.find("Cannot open") != std::string::npos, missing.Error);
  }

  // A header that claims 353,535,235,358 vertices, as ../shared's broken/out-of-memory.off does,
  // made here so that a plain clone runs it: refused before allocating.
  const std::string outOfMemory =
    write("out-of-memory.off", "OFF\n353535235358 3535 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  const long before = PeakResidentKilobytes();
  const ReadResult huge = Read(outOfMemory);
  const long growth = PeakResidentKilobytes() - before;
  check.True("out-of-memory.off refused", !huge.Error.empty() && huge.Points == 0, huge.Error);
  std::cout << "out-of-memory.off: peak resident memory grew by " << growth << " KiB\n";
  check.True("out-of-memory.off: peak memory grows by less than 16 MiB", growth < 16 * 1024,
    std::to_string(growth) + " KiB");
  return check.Result();
}
