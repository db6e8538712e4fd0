// SPDX-License-Identifier: BSD-3-Clause
// mesh-skeleton: reads a surface mesh, checks and prepares it, and reports what it found.
//
// The skeleton stages are not part of this build yet: the tool says so, and refuses to pretend
// (`-o` exits with status 3 and writes nothing) rather than write something that is not a
// skeleton.
#include "vtkErrorMessageObserver.h"
#include "vtkExecutive.h"
#include "vtkMeshFileReader.h"
#include "vtkMeshPreparation.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkXMLPolyDataWriter.h"

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{

// Exit statuses, documented in --help.
constexpr int ExitSuccess = 0;
constexpr int ExitBadInput = 1;
constexpr int ExitUsage = 2;
constexpr int ExitNotAvailable = 3;
constexpr int ExitOutputFailed = 4;

struct Options
{
  std::string Input;
  std::string SkeletonOutput;
  std::string PreparedOutput;
  bool Json = false;
  bool Force = false;
  double MergeTolerance = 0.0;
};

struct OptionDescription
{
  const char* Flags;
  const char* Argument;
  const char* Help;
};

const std::vector<OptionDescription>& OptionTable()
{
  static const std::vector<OptionDescription> table = {
    { "-o, --output", "SKELETON.vtp",
      "write the skeleton (not available yet in this build: exits with status 3)" },
    { "--prepared", "MESH.vtp", "write the prepared triangle mesh (with ComponentId arrays)" },
    { "--json", nullptr, "print one JSON object on standard output instead of the text report" },
    { "--merge-tolerance", "FRACTION",
      "merge points closer than FRACTION of the bounding-box diagonal (default 0: exact)" },
    { "--force", nullptr, "overwrite output files that already exist" },
    { "-h, --help", nullptr, "print this help and exit" },
    { "--version", nullptr, "print the version and exit" },
  };
  return table;
}

void PrintHelp(std::ostream& stream)
{
  stream << "usage: mesh-skeleton INPUT [-o SKELETON.vtp] [--json] [options]\n\n"
         << "Reads a closed triangle mesh (.off .obj .ply .stl .vtp .vtk), checks and prepares it\n"
         << "(triangulation, merged points, degenerate triangles dropped) and reports vertices,\n"
         << "faces, connected components, boundary loops, non-manifold edges and genus.\n\n"
         << "options:\n";
  for (const auto& option : OptionTable())
  {
    std::string flags = option.Flags;
    if (option.Argument)
    {
      flags += std::string(" ") + option.Argument;
    }
    stream << "  " << std::left << std::setw(32) << flags << option.Help << "\n";
  }
  stream << "\nexit status: 0 success, 1 unreadable or invalid input, 2 usage error,\n"
         << "3 requested result not available in this build, 4 an output could not be written.\n";
}

std::string JsonString(const std::string& text)
{
  std::ostringstream out;
  out << '"';
  for (unsigned char c : text)
  {
    switch (c)
    {
      case '"':
        out << "\\\"";
        break;
      case '\\':
        out << "\\\\";
        break;
      case '\n':
        out << "\\n";
        break;
      case '\t':
        out << "\\t";
        break;
      default:
        if (c < 0x20)
        {
          out << "\\u" << std::hex << std::setw(4) << std::setfill('0') << int(c) << std::dec;
        }
        else
        {
          out << c;
        }
    }
  }
  out << '"';
  return out.str();
}

/// Parses the command line; on a usage error prints one line and returns false with `status` set.
bool ParseArguments(int argc, char* argv[], Options& options, int& status)
{
  auto usageError = [&status](const std::string& message)
  {
    std::cerr << "mesh-skeleton: " << message << " (see --help)\n";
    status = ExitUsage;
    return false;
  };
  for (int i = 1; i < argc; ++i)
  {
    const std::string argument = argv[i];
    auto value = [&](std::string& target)
    {
      if (i + 1 >= argc)
      {
        return usageError("option " + argument + " needs a value");
      }
      target = argv[++i];
      return true;
    };
    if (argument == "-h" || argument == "--help")
    {
      PrintHelp(std::cout);
      status = ExitSuccess;
      return false;
    }
    if (argument == "--version")
    {
      std::cout << "mesh-skeleton " << MESHSKELETON_VERSION << "\n";
      status = ExitSuccess;
      return false;
    }
    if (argument == "-o" || argument == "--output")
    {
      if (!value(options.SkeletonOutput))
      {
        return false;
      }
    }
    else if (argument == "--prepared")
    {
      if (!value(options.PreparedOutput))
      {
        return false;
      }
    }
    else if (argument == "--json")
    {
      options.Json = true;
    }
    else if (argument == "--force")
    {
      options.Force = true;
    }
    else if (argument == "--merge-tolerance")
    {
      std::string text;
      if (!value(text))
      {
        return false;
      }
      char* end = nullptr;
      options.MergeTolerance = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end != '\0' || !(options.MergeTolerance >= 0.0) ||
        options.MergeTolerance > 0.1)
      {
        return usageError("--merge-tolerance needs a number in [0, 0.1], not '" + text + "'");
      }
    }
    else if (!argument.empty() && argument[0] == '-' && argument != "-")
    {
      return usageError("unknown option '" + argument + "'");
    }
    else if (options.Input.empty())
    {
      options.Input = argument;
    }
    else
    {
      return usageError("more than one input file ('" + options.Input + "', '" + argument + "')");
    }
  }
  if (options.Input.empty())
  {
    return usageError("no input file given");
  }
  return true;
}

bool FileExists(const std::string& path)
{
  return static_cast<bool>(std::ifstream(path));
}

} // namespace

int main(int argc, char* argv[])
{
  Options options;
  int status = ExitSuccess;
  if (!ParseArguments(argc, argv, options, status))
  {
    return status;
  }
  for (const std::string* output : { &options.SkeletonOutput, &options.PreparedOutput })
  {
    if (output->empty())
    {
      continue;
    }
    if (*output == options.Input)
    {
      std::cerr << "mesh-skeleton: the output '" << *output << "' is the input file\n";
      return ExitUsage;
    }
    if (!options.Force && FileExists(*output))
    {
      std::cerr << "mesh-skeleton: '" << *output << "' exists; pass --force to overwrite it\n";
      return ExitUsage;
    }
  }
  if (!options.SkeletonOutput.empty())
  {
    std::cerr << "mesh-skeleton: the skeleton stages are not part of this build yet; no skeleton "
                 "was computed and '"
              << options.SkeletonOutput << "' was not written\n";
    return ExitNotAvailable;
  }

  const auto start = std::chrono::steady_clock::now();
  if (!vtkMeshFileReader::IsSupportedExtension(options.Input.c_str()))
  {
    std::cerr << "mesh-skeleton: unsupported format '" << options.Input
              << "': expected .off .obj .ply .stl .vtp or .vtk\n";
    return ExitBadInput;
  }
  vtkNew<vtkErrorMessageObserver> errors;
  vtkNew<vtkMeshFileReader> reader;
  reader->SetFileName(options.Input.c_str());
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->Update();
  if (errors->HasError())
  {
    std::cerr << "mesh-skeleton: " << reader->GetErrorMessage() << "\n";
    return ExitBadInput;
  }
  vtkNew<vtkMeshPreparation> preparation;
  preparation->SetInputConnection(reader->GetOutputPort());
  preparation->SetMergeTolerance(options.MergeTolerance);
  preparation->AddObserver(vtkCommand::ErrorEvent, errors);
  preparation->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  preparation->Update();
  if (errors->HasError())
  {
    std::cerr << "mesh-skeleton: " << options.Input << ": " << errors->GetErrorMessage() << "\n";
    return ExitBadInput;
  }
  vtkPolyData* mesh = preparation->GetOutput();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (!options.PreparedOutput.empty())
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(options.PreparedOutput.c_str());
    writer->SetInputData(mesh);
    writer->AddObserver(vtkCommand::ErrorEvent, errors);
    if (!writer->Write() || errors->HasError())
    {
      std::cerr << "mesh-skeleton: cannot write '" << options.PreparedOutput << "'\n";
      return ExitOutputFailed;
    }
  }

  if (options.Json)
  {
    std::cout << "{\"input\": " << JsonString(options.Input)
              << ", \"vertices\": " << mesh->GetNumberOfPoints()
              << ", \"faces\": " << mesh->GetNumberOfPolys()
              << ", \"components\": " << preparation->GetNumberOfComponents()
              << ", \"boundary_loops\": " << preparation->GetNumberOfBoundaryLoops()
              << ", \"non_manifold_edges\": " << preparation->GetNumberOfNonManifoldEdges()
              << ", \"euler_characteristic\": " << preparation->GetEulerCharacteristic()
              << ", \"genus\": " << preparation->GetGenus()
              << ", \"removed_points\": " << preparation->GetNumberOfRemovedPoints()
              << ", \"dropped_cells\": " << preparation->GetNumberOfDroppedCells()
              << ", \"skeleton\": false"
              << ", \"seconds\": " << std::setprecision(6) << seconds << "}\n";
  }
  else
  {
    std::cout << options.Input << "\n"
              << "  vertices            " << mesh->GetNumberOfPoints() << "\n"
              << "  faces               " << mesh->GetNumberOfPolys() << "\n"
              << "  components          " << preparation->GetNumberOfComponents() << "\n"
              << "  boundary loops      " << preparation->GetNumberOfBoundaryLoops() << "\n"
              << "  non-manifold edges  " << preparation->GetNumberOfNonManifoldEdges() << "\n"
              << "  Euler characteristic " << preparation->GetEulerCharacteristic() << "\n"
              << "  genus               "
              << (preparation->GetGenus() < 0 ? std::string("undefined (non-manifold)")
                                              : std::to_string(preparation->GetGenus()))
              << "\n"
              << "  removed points      " << preparation->GetNumberOfRemovedPoints() << "\n"
              << "  dropped cells       " << preparation->GetNumberOfDroppedCells() << "\n"
              << "  seconds             " << std::setprecision(3) << seconds << "\n"
              << "No skeleton computed: the skeleton stages are not part of this build yet.\n";
  }
  return ExitSuccess;
}
