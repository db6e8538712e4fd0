// SPDX-License-Identifier: BSD-3-Clause
// mesh-skeleton: reads a closed surface mesh, checks and prepares it, computes its curve skeleton
// with vtkMeshSkeleton and writes the skeleton, the segmented mesh and a picture on request.
#include "HugePageRestart.h"
#include "OutputFile.h"
#include "SkeletonViewLoader.h"
#include "vtkDataArray.h"
#include "vtkErrorMessageObserver.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkLogger.h"
#include "vtkMeshFileReader.h"
#include "vtkMeshPreparation.h"
#include "vtkMeshSkeleton.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSkeletonWriter.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkXMLPolyDataWriter.h"

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace
{

// Exit statuses, documented in --help.
constexpr int ExitSuccess = 0;
constexpr int ExitBadInput = 1;
constexpr int ExitUsage = 2;
constexpr int ExitOutputFailed = 4;

/// Inputs from this size on are computed in transparent huge pages (HugePageRestart.h): the
/// restart costs the start-up once more (about 0.05 s), which a 2 MB mesh (some 25,000 vertices
/// of OFF text) already wins back (DESIGN.md, Start-up and scaling).
constexpr long long HugePageInputBytes = 2 << 20;

/// The filters whose defaults and ranges the options take, default-constructed: every default is
/// written once, in the core's parameters, which the filters initialize from.
vtkMeshSkeleton* DefaultSkeleton()
{
  static const vtkNew<vtkMeshSkeleton> skeleton;
  return skeleton;
}

vtkMeshPreparation* DefaultPreparation()
{
  static const vtkNew<vtkMeshPreparation> preparation;
  return preparation;
}

struct Options
{
  std::string Input;
  std::string SkeletonOutput;
  std::string SkeletonFormat; ///< --format; empty: by the extension of -o
  std::string SegmentationOutput;
  std::string PngOutput;
  std::string PreparedOutput;
  bool Json = false;
  bool Force = false;
  bool ReportOnly = false;
  bool FineFeatures = DefaultSkeleton()->GetFineFeatures();
  bool RefineBoundaries = DefaultSkeleton()->GetRefineBoundaries();
  bool KeepInside = DefaultSkeleton()->GetKeepInside();
  double MergeTolerance = DefaultPreparation()->GetMergeTolerance();
  double RoundCoreAxisRatio = DefaultSkeleton()->GetRoundCoreAxisRatio();
  int GeodesicMethod = DefaultSkeleton()->GetGeodesicMethod();
  int NumberOfLandmarks = DefaultSkeleton()->GetNumberOfLandmarks();
  int NumberOfNodeRings = DefaultSkeleton()->GetNumberOfNodeRings();
  int MirrorMethod = DefaultSkeleton()->GetMirrorMethod();
  int Repair = DefaultSkeleton()->GetRepair();
  int ProxyVertices = DefaultSkeleton()->GetProxyVertices();
};

/// The values of --geodesic and --mirror: a name, the filter's enumeration value and a note.
struct Choice
{
  const char* Name;
  int Value;
  const char* Note;
};

const std::vector<Choice> GeodesicChoices = {
  { "heat", vtkMeshSkeleton::HEAT, nullptr },
  { "fastmarching", vtkMeshSkeleton::FASTMARCHING, nullptr },
  { "exact", vtkMeshSkeleton::EXACT, nullptr },
  { "dijkstra", vtkMeshSkeleton::DIJKSTRA, nullptr },
};

const std::vector<Choice> RepairChoices = {
  { "off", vtkMeshPreparation::REPAIR_OFF, nullptr },
  { "fill-holes", vtkMeshPreparation::REPAIR_FILL_HOLES, nullptr },
  { "wrap", vtkMeshPreparation::REPAIR_WRAP, "a watertight proxy of all parts" },
  { "auto", vtkMeshPreparation::REPAIR_AUTO, "the least that closes every part" },
};

const std::vector<Choice> MirrorChoices = {
  { "flipping", vtkMeshSkeleton::FLIPPING, "finds the limbs of real meshes" },
  { "inversion", vtkMeshSkeleton::INVERSION, "the paper's" },
};

/// "a, b or c"; with `describe`, each with its note and the default, `defaultValue`, marked:
/// "flipping (default, finds the limbs of real meshes) or inversion (the paper's)".
std::string ChoiceList(const std::vector<Choice>& choices, bool describe, int defaultValue = 0)
{
  std::string list;
  for (std::size_t i = 0; i < choices.size(); ++i)
  {
    list += i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ";
    list += choices[i].Name;
    std::string notes = describe && choices[i].Value == defaultValue ? "default" : "";
    if (describe && choices[i].Note)
    {
      notes += (notes.empty() ? "" : ", ") + std::string(choices[i].Note);
    }
    list += notes.empty() ? "" : " (" + notes + ")";
  }
  return list;
}

template <typename T>
std::string ToText(T value)
{
  std::ostringstream text;
  text << value;
  return text.str();
}

/// "(default N, MIN..MAX)" of a clamped setting, as the filter states them.
template <typename T>
std::string DefaultAndRange(T value, T minimum, T maximum)
{
  return "(default " + ToText(value) + ", " + ToText(minimum) + ".." + ToText(maximum) + ")";
}

std::string OnOff(bool value)
{
  return value ? "on" : "off";
}

struct OptionDescription
{
  const char* Flags;
  const char* Argument;
  std::string Help;
};

const std::vector<OptionDescription>& OptionTable()
{
  vtkMeshSkeleton* skeleton = DefaultSkeleton();
  vtkMeshPreparation* preparation = DefaultPreparation();
  static const std::vector<OptionDescription> table = {
    { "-o, --output", "SKELETON.vtp",
      "write the skeleton (lines with Radius, SegmentId, NodeType; cell BranchId)" },
    { "--format", "FORMAT",
      "format of -o: vtp, swc, tgf, json or csv (default: its extension, else vtp)" },
    { "--segmentation", "SEG.vtp",
      "write the segmented mesh (SegmentId, FeaturePoint, ConnectingRing)" },
    { "--png", "VIEW.png",
      "render the skeleton over the translucent mesh (needs X or offscreen VTK)" },
    { "--prepared", "MESH.vtp", "write the prepared triangle mesh (with ComponentId arrays)" },
    { "--report-only", nullptr, "only check and prepare the mesh and report it; no skeleton" },
    { "--geodesic", "METHOD", ChoiceList(GeodesicChoices, true, skeleton->GetGeodesicMethod()) },
    { "--landmarks", "N",
      "landmarks of the MDS embedding " +
        DefaultAndRange(skeleton->GetNumberOfLandmarks(), skeleton->GetNumberOfLandmarksMinValue(),
          skeleton->GetNumberOfLandmarksMaxValue()) },
    { "--node-rings", "N",
      "node rings per branch " +
        DefaultAndRange(skeleton->GetNumberOfNodeRings(), skeleton->GetNumberOfNodeRingsMinValue(),
          skeleton->GetNumberOfNodeRingsMaxValue()) },
    { "--mirror", "METHOD",
      "core by " + ChoiceList(MirrorChoices, true, skeleton->GetMirrorMethod()) },
    { "--fine-features", nullptr,
      "also find small features (ears, beaks) that larger ones mask (default " +
        OnOff(skeleton->GetFineFeatures()) + ")" },
    { "--refine-boundaries", nullptr,
      "move each connecting ring to a short cut along the concave crease (minimum cut, default " +
        OnOff(skeleton->GetRefineBoundaries()) + ")" },
    { "--round-core-ratio", "R",
      "a core whose longest axis is under R times the second is its center " +
        DefaultAndRange(skeleton->GetRoundCoreAxisRatio(),
          skeleton->GetRoundCoreAxisRatioMinValue(), skeleton->GetRoundCoreAxisRatioMaxValue()) },
    { "--no-keep-inside", nullptr,
      std::string("do not move skeleton points that fall outside the mesh back inside ") +
        (skeleton->GetKeepInside() ? "(moved by default)" : "(left outside by default)") },
    { "--json", nullptr, "print one JSON object on standard output instead of the text report" },
    { "--merge-tolerance", "FRACTION",
      "merge points closer than FRACTION of the bounding-box diagonal " +
        DefaultAndRange(preparation->GetMergeTolerance(), preparation->GetMergeToleranceMinValue(),
          preparation->GetMergeToleranceMaxValue()) +
        "; 0 merges only coincident points" },
    { "--repair", "MODE",
      "repair holes, part soups and low-poly parts: " +
        ChoiceList(RepairChoices, true, skeleton->GetRepair()) },
    { "--proxy-vertices", "N",
      "segment a larger component on a simplification of about N vertices, 0 never " +
        DefaultAndRange(skeleton->GetProxyVertices(), skeleton->GetProxyVerticesMinValue(),
          skeleton->GetProxyVerticesMaxValue()) },
    { "--force", nullptr, "overwrite output files that already exist" },
    { "-h, --help", nullptr, "print this help and exit" },
    { "--version", nullptr, "print the version and exit" },
  };
  return table;
}

void PrintHelp(std::ostream& stream)
{
  stream
    << "usage: mesh-skeleton INPUT [-o SKELETON.vtp] [--segmentation SEG.vtp] [--png VIEW.png]\n"
    << "                     [--json] [options]\n\n"
    << "Reads a closed triangle mesh (.off .obj .ply .stl .vtp .vtk), checks and prepares it\n"
    << "(triangulation, merged points, degenerate triangles dropped), computes its curve\n"
    << "skeleton by prominent segmentation (one tree per connected component) and reports\n"
    << "the mesh, the feature points, the branches and the time of each stage.\n\n"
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
  stream << "\nexit status: 0 success, 1 unreadable or invalid input (or no skeleton could be\n"
         << "computed), 2 usage error, 4 an output could not be written.\n";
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
  vtkMeshSkeleton* skeleton = DefaultSkeleton();
  vtkMeshPreparation* preparation = DefaultPreparation();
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
    // The option's value as an int or a double in [minimum, maximum], the filter's clamp range.
    auto number = [&](auto& target, auto minimum, auto maximum)
    {
      std::string text;
      if (!value(text))
      {
        return false;
      }
      constexpr bool integer = std::is_integral<std::decay_t<decltype(target)>>::value;
      char* end = nullptr;
      const double parsed =
        integer ? double(std::strtol(text.c_str(), &end, 10)) : std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end != '\0' || !(parsed >= minimum) || !(parsed <= maximum))
      {
        return usageError(argument + " needs " + (integer ? "an integer" : "a number") + " in [" +
          ToText(minimum) + ", " + ToText(maximum) + "], not '" + text + "'");
      }
      target = static_cast<std::decay_t<decltype(target)>>(parsed);
      return true;
    };
    // The option's value as one of `choices`.
    auto choice = [&](const std::vector<Choice>& choices, int& target)
    {
      std::string name;
      if (!value(name))
      {
        return false;
      }
      for (const Choice& candidate : choices)
      {
        if (name == candidate.Name)
        {
          target = candidate.Value;
          return true;
        }
      }
      return usageError(argument + " takes " + ChoiceList(choices, false) + ", not '" + name + "'");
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
    else if (argument == "--format")
    {
      if (!value(options.SkeletonFormat))
      {
        return false;
      }
      if (options.SkeletonFormat != "vtp" &&
        vtkSkeletonWriter::FileFormatFromName(options.SkeletonFormat.c_str()) < 0)
      {
        return usageError(
          "--format takes vtp, swc, tgf, json or csv, not '" + options.SkeletonFormat + "'");
      }
    }
    else if (argument == "--prepared")
    {
      if (!value(options.PreparedOutput))
      {
        return false;
      }
    }
    else if (argument == "--segmentation")
    {
      if (!value(options.SegmentationOutput))
      {
        return false;
      }
    }
    else if (argument == "--png")
    {
      if (!value(options.PngOutput))
      {
        return false;
      }
    }
    else if (argument == "--report-only")
    {
      options.ReportOnly = true;
    }
    else if (argument == "--fine-features")
    {
      options.FineFeatures = true;
    }
    else if (argument == "--refine-boundaries")
    {
      options.RefineBoundaries = true;
    }
    else if (argument == "--no-keep-inside")
    {
      options.KeepInside = false;
    }
    else if (argument == "--geodesic")
    {
      if (!choice(GeodesicChoices, options.GeodesicMethod))
      {
        return false;
      }
    }
    else if (argument == "--repair")
    {
      if (!choice(RepairChoices, options.Repair))
      {
        return false;
      }
    }
    else if (argument == "--mirror")
    {
      if (!choice(MirrorChoices, options.MirrorMethod))
      {
        return false;
      }
    }
    else if (argument == "--landmarks")
    {
      if (!number(options.NumberOfLandmarks, skeleton->GetNumberOfLandmarksMinValue(),
            skeleton->GetNumberOfLandmarksMaxValue()))
      {
        return false;
      }
    }
    else if (argument == "--proxy-vertices")
    {
      if (!number(options.ProxyVertices, skeleton->GetProxyVerticesMinValue(),
            skeleton->GetProxyVerticesMaxValue()))
      {
        return false;
      }
    }
    else if (argument == "--node-rings")
    {
      if (!number(options.NumberOfNodeRings, skeleton->GetNumberOfNodeRingsMinValue(),
            skeleton->GetNumberOfNodeRingsMaxValue()))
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
      if (!number(options.MergeTolerance, preparation->GetMergeToleranceMinValue(),
            preparation->GetMergeToleranceMaxValue()))
      {
        return false;
      }
    }
    else if (argument == "--round-core-ratio")
    {
      if (!number(options.RoundCoreAxisRatio, skeleton->GetRoundCoreAxisRatioMinValue(),
            skeleton->GetRoundCoreAxisRatioMaxValue()))
      {
        return false;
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

/// The outputs asked for, with what each one is for, as the messages name them.
std::vector<std::pair<const std::string*, const char*>> RequestedOutputs(const Options& options)
{
  std::vector<std::pair<const std::string*, const char*>> outputs;
  for (const auto& output : { std::make_pair(&options.SkeletonOutput, "--output"),
         std::make_pair(&options.SegmentationOutput, "--segmentation"),
         std::make_pair(&options.PngOutput, "--png"),
         std::make_pair(&options.PreparedOutput, "--prepared") })
  {
    if (!output.first->empty())
    {
      outputs.push_back(output);
    }
  }
  return outputs;
}

/// Checks every output before any work, so that nothing is computed for an output that cannot
/// be written: none is the input or another output (by file identity), an existing one needs
/// --force, and each folder must exist and be writable. Prints one line and returns the exit
/// status on failure; ExitSuccess when all are fine.
int CheckOutputs(const Options& options)
{
  const auto outputs = RequestedOutputs(options);
  for (std::size_t i = 0; i < outputs.size(); ++i)
  {
    const std::string& output = *outputs[i].first;
    if (meshskeleton::IsSameFile(output, options.Input))
    {
      std::cerr << "mesh-skeleton: the output '" << output << "' is the input file\n";
      return ExitUsage;
    }
    for (std::size_t j = 0; j < i; ++j)
    {
      if (meshskeleton::IsSameFile(output, *outputs[j].first))
      {
        std::cerr << "mesh-skeleton: " << outputs[j].second << " and " << outputs[i].second
                  << " name the same file '" << output << "'\n";
        return ExitUsage;
      }
    }
    if (!options.Force && meshskeleton::FileExists(output))
    {
      std::cerr << "mesh-skeleton: '" << output << "' exists; pass --force to overwrite it\n";
      return ExitUsage;
    }
    const std::string problem = meshskeleton::CheckOutputPath(output);
    if (!problem.empty())
    {
      std::cerr << "mesh-skeleton: cannot write '" << output << "': " << problem << "\n";
      return ExitOutputFailed;
    }
  }
  return ExitSuccess;
}

/// What the preparation's repair did, from the field data of its output, which the skeleton
/// filter's segmented mesh carries too (see vtkMeshPreparation).
struct RepairReport
{
  explicit RepairReport(vtkFieldData* fieldData)
  {
    if (auto* done = vtkStringArray::SafeDownCast(fieldData->GetAbstractArray("Repair")))
    {
      this->Done = done->GetValue(0);
    }
    auto value = [fieldData](const char* name)
    {
      vtkDataArray* array = fieldData->GetArray(name);
      return array && array->GetNumberOfTuples() > 0 ? array->GetTuple1(0) : 0.0;
    };
    this->FilledHoles = static_cast<vtkIdType>(value("NumberOfFilledHoles"));
    this->OpenBoundaryLoops = static_cast<vtkIdType>(value("NumberOfOpenBoundaryLoops"));
    this->Vertices = static_cast<vtkIdType>(value("NumberOfOutputPoints"));
    this->Seconds = value("RepairSeconds");
  }

  std::string Done = "none";
  vtkIdType FilledHoles = 0;
  vtkIdType OpenBoundaryLoops = 0;
  vtkIdType Vertices = 0;
  double Seconds = 0.0;
};

/// Writes the outputs complete or not at all: each to a temporary file beside its target, all
/// renamed over their targets together only once every one was written (a failure late in the
/// run leaves none of them, and every file they would replace as it was).
class OutputWriter
{
public:
  /// Writes `data` as VTK XML polydata for `target`; false after printing why it failed.
  bool WritePolyData(vtkPolyData* data, const std::string& target)
  {
    meshskeleton::OutputFile* file = this->Begin(target);
    if (!file)
    {
      return false;
    }
    // Binary data inside each array, not appended after the XML: VTK 9.2's XML reader (ParaView
    // 5.11's) fails on some appended files with Debian 12's current expat (its reparse
    // deferral), and every reader takes inline data. VTK's inline writer crashes when its file
    // write fails (a full disk), so it writes to a string and the file is written here.
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetDataModeToBinary();
    writer->WriteToOutputStringOn();
    writer->SetInputData(data);
    writer->AddObserver(vtkCommand::ErrorEvent, this->Errors);
    writer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->Errors);
    this->Errors->Clear();
    if (!writer->Write() || this->Errors->HasError())
    {
      return this->Fail(
        target, this->Errors->HasError() ? this->Errors->GetErrorMessage() : "the writer failed");
    }
    const std::string text = writer->GetOutputString();
    std::ofstream stream(file->GetTemporaryPath(), std::ios::binary | std::ios::trunc);
    stream.write(text.data(), static_cast<std::streamsize>(text.size()));
    stream.close();
    if (!stream)
    {
      const int error = errno;
      return this->Fail(target, error != 0 ? std::strerror(error) : "the write failed");
    }
    return true;
  }

  /// Writes the skeleton `data` for `target` in `format` (or its extension's: SWC, TGF, JSON,
  /// CSV, whose writer may add a file beside it), else as VTK XML polydata.
  bool WriteSkeleton(vtkPolyData* data, const std::string& target, const std::string& format)
  {
    auto writer = vtkSmartPointer<vtkSkeletonWriter>::Take(
      vtkSkeletonWriter::NewForFileName(target.c_str(), format.c_str()));
    if (!writer || format == "vtp")
    {
      return this->WritePolyData(data, target);
    }
    writer->SetInputData(data);
    writer->AddObserver(vtkCommand::ErrorEvent, this->Errors);
    this->Errors->Clear();
    if (!writer->WriteInto(this->Files))
    {
      // The writer's own message names the file and the reason.
      std::cerr << "mesh-skeleton: "
                << (this->Errors->HasError() ? this->Errors->GetErrorMessage()
                                             : "cannot write '" + target + "'")
                << "\n";
      return false;
    }
    return true;
  }

  /// Renders the picture of the skeleton over `mesh` for `target`; false after printing why not.
  bool WritePicture(
    vtkPolyData* mesh, vtkPolyData* lines, vtkPolyData* featurePoints, const std::string& target)
  {
    meshskeleton::OutputFile* file = this->Begin(target);
    std::string error;
    if (!file)
    {
      return false;
    }
    const meshskeleton::SkeletonViewFunctions* view = meshskeleton::LoadSkeletonView(error);
    if (!view ||
      !view->WriteSkeletonView(
        mesh, lines, featurePoints, file->GetTemporaryPath(), 1000, 800, error))
    {
      return this->Fail(target, error);
    }
    return true;
  }

  /// Renames every written file over its target, all or none; false after printing why not.
  bool Commit()
  {
    if (!this->Files.Commit())
    {
      std::cerr << "mesh-skeleton: " << this->Files.GetError() << "\n";
      return false;
    }
    return true;
  }

private:
  meshskeleton::OutputFile* Begin(const std::string& target)
  {
    meshskeleton::OutputFile* file = this->Files.Add(target);
    if (!file)
    {
      std::cerr << "mesh-skeleton: " << this->Files.GetError() << "\n";
    }
    return file;
  }

  bool Fail(const std::string& target, const std::string& reason)
  {
    std::cerr << "mesh-skeleton: cannot write '" << target << "': " << reason << "\n";
    return false;
  }

  vtkNew<vtkErrorMessageObserver> Errors;
  meshskeleton::OutputFileSet Files;
};

} // namespace

int main(int argc, char* argv[])
{
  Options options;
  int status = ExitSuccess;
  if (!ParseArguments(argc, argv, options, status))
  {
    return status;
  }
  meshskeleton::RestartWithHugePagesIfLarge(argv, options.Input, HugePageInputBytes);
  if (options.ReportOnly &&
    !(options.SkeletonOutput.empty() && options.SegmentationOutput.empty() &&
      options.PngOutput.empty()))
  {
    std::cerr << "mesh-skeleton: --report-only computes no skeleton; it cannot be combined with "
                 "-o, --segmentation or --png\n";
    return ExitUsage;
  }
  status = CheckOutputs(options);
  if (status != ExitSuccess)
  {
    return status;
  }
  // A skeleton format may write more than the file named (CSV: the edges beside the nodes).
  auto skeletonWriter = vtkSmartPointer<vtkSkeletonWriter>::Take(vtkSkeletonWriter::NewForFileName(
    options.SkeletonOutput.c_str(), options.SkeletonFormat.c_str()));
  for (int i = 1; skeletonWriter && i < skeletonWriter->GetNumberOfOutputFiles(); ++i)
  {
    const std::string companion = skeletonWriter->GetOutputFileName(i);
    if (!options.Force && meshskeleton::FileExists(companion))
    {
      std::cerr << "mesh-skeleton: '" << companion << "' exists; pass --force to overwrite it\n";
      return ExitUsage;
    }
  }
  if (!options.PngOutput.empty())
  {
    // The picture library is loaded here, before any work, and only for a picture.
    std::string why;
    const meshskeleton::SkeletonViewFunctions* view = meshskeleton::LoadSkeletonView(why);
    if (!view || !view->CanRender(why))
    {
      std::cerr << "mesh-skeleton: cannot write '" << options.PngOutput << "': " << why << "\n";
      return ExitOutputFailed;
    }
  }

  const auto start = std::chrono::steady_clock::now();
  if (!vtkMeshFileReader::IsSupportedExtension(options.Input.c_str()))
  {
    std::cerr << "mesh-skeleton: unsupported format '" << options.Input
              << "': expected .off .obj .ply .stl .vtp or .vtk\n";
    return ExitBadInput;
  }
  // VTK's messages come to `errors` rather than to the terminal: each failure is one line.
  vtkNew<vtkErrorMessageObserver> errors;
  errors->SetCaptureOutputWindow(true);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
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
  // The one preparation of the run: its report describes the mesh as read, its output is what
  // --prepared writes and what the skeleton filter computes on (port 1), so that the filter does
  // not prepare the mesh again; the filter keeps the mesh as read (port 0), onto which it maps
  // the segmentation of a repaired mesh.
  const auto preparationStart = std::chrono::steady_clock::now();
  vtkNew<vtkMeshPreparation> preparation;
  preparation->SetInputConnection(reader->GetOutputPort());
  preparation->SetMergeTolerance(options.MergeTolerance);
  preparation->SetRepair(options.Repair);
  preparation->AddObserver(vtkCommand::ErrorEvent, errors);
  preparation->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  preparation->Update();
  if (errors->HasError())
  {
    std::cerr << "mesh-skeleton: " << options.Input << ": " << errors->GetErrorMessage() << "\n";
    return ExitBadInput;
  }
  const double preparationSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - preparationStart).count();
  vtkPolyData* mesh = preparation->GetOutput();

  vtkNew<vtkMeshSkeleton> skeleton;
  if (!options.ReportOnly)
  {
    skeleton->SetInputConnection(0, reader->GetOutputPort());
    skeleton->SetInputConnection(1, preparation->GetOutputPort());
    // Prepared already; the filter's Repair only says, in its warnings, what was done.
    skeleton->SetRepair(options.Repair);
    skeleton->SetGeodesicMethod(options.GeodesicMethod);
    skeleton->SetNumberOfLandmarks(options.NumberOfLandmarks);
    skeleton->SetNumberOfNodeRings(options.NumberOfNodeRings);
    skeleton->SetFineFeatures(options.FineFeatures);
    skeleton->SetMirrorMethod(options.MirrorMethod);
    skeleton->SetRefineBoundaries(options.RefineBoundaries);
    skeleton->SetRoundCoreAxisRatio(options.RoundCoreAxisRatio);
    skeleton->SetKeepInside(options.KeepInside);
    skeleton->SetProxyVertices(options.ProxyVertices);
    skeleton->AddObserver(vtkCommand::ErrorEvent, errors);
    skeleton->AddObserver(vtkCommand::WarningEvent, errors);
    skeleton->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
    skeleton->Update();
    if (errors->HasError())
    {
      std::cerr << "mesh-skeleton: " << options.Input
                << ": no skeleton: " << errors->GetErrorMessage() << "\n";
      return ExitBadInput;
    }
    // A skeleton needs a point, and lines wherever it has branches.
    vtkPolyData* lines = skeleton->GetOutput(0);
    if (lines->GetNumberOfPoints() == 0 ||
      (skeleton->GetNumberOfBranches() > 0 && lines->GetNumberOfLines() == 0))
    {
      // One line: the first remark (what the mesh is, e.g. an open surface) and the last (what
      // failed at the end), or what was found.
      const int remarks = errors->GetNumberOfWarnings();
      std::string reason = remarks > 0 ? errors->GetWarning(0)
                                       : std::to_string(skeleton->GetNumberOfBranches()) +
          " branches were found but no skeleton line joins them.";
      if (remarks > 1 && reason != errors->GetWarning(remarks - 1))
      {
        if (!reason.empty() && reason.back() == '.')
        {
          reason.pop_back();
        }
        reason += "; last: " + std::string(errors->GetWarning(remarks - 1));
      }
      std::cerr << "mesh-skeleton: " << options.Input << ": no skeleton: " << reason << "\n";
      return ExitBadInput;
    }
    for (int i = 0; i < errors->GetNumberOfWarnings(); ++i)
    {
      std::cerr << "mesh-skeleton: warning: " << errors->GetWarning(i) << "\n";
    }
  }
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const RepairReport repair(mesh->GetFieldData());

  // Outputs, each only when asked for, complete or not at all.
  OutputWriter writer;
  if ((!options.PreparedOutput.empty() && !writer.WritePolyData(mesh, options.PreparedOutput)) ||
    (!options.SkeletonOutput.empty() &&
      !writer.WriteSkeleton(
        skeleton->GetOutput(0), options.SkeletonOutput, options.SkeletonFormat)) ||
    (!options.SegmentationOutput.empty() &&
      !writer.WritePolyData(skeleton->GetOutput(1), options.SegmentationOutput)) ||
    // The segmented mesh under the picture: the one read, also when the skeleton is a repaired
    // proxy's.
    (!options.PngOutput.empty() &&
      !writer.WritePicture(skeleton->GetOutput(1), skeleton->GetOutput(0), skeleton->GetOutput(2),
        options.PngOutput)) ||
    !writer.Commit())
  {
    return ExitOutputFailed;
  }

  // Ends and junctions of the skeleton, and the stage times of its field data.
  vtkPolyData* lines = skeleton->GetOutput(0);
  int ends = 0, junctions = 0;
  if (vtkDataArray* nodeTypes = lines->GetPointData()->GetArray("NodeType"))
  {
    for (vtkIdType i = 0; i < nodeTypes->GetNumberOfTuples(); ++i)
    {
      ends += nodeTypes->GetTuple1(i) == 1 ? 1 : 0;
      junctions += nodeTypes->GetTuple1(i) == 2 ? 1 : 0;
    }
  }
  auto field = [lines](const char* name)
  {
    vtkDataArray* array = lines->GetFieldData()->GetArray(name);
    return array ? array->GetTuple1(0) : 0.0;
  };

  if (options.Json)
  {
    std::cout << std::setprecision(6) << "{\"input\": " << JsonString(options.Input)
              << ", \"vertices\": " << preparation->GetNumberOfCleanedPoints()
              << ", \"faces\": " << preparation->GetNumberOfCleanedTriangles()
              << ", \"components\": " << preparation->GetNumberOfComponents()
              << ", \"boundary_loops\": " << preparation->GetNumberOfBoundaryLoops()
              << ", \"non_manifold_edges\": " << preparation->GetNumberOfNonManifoldEdges()
              << ", \"euler_characteristic\": " << preparation->GetEulerCharacteristic()
              << ", \"genus\": " << preparation->GetGenus()
              << ", \"removed_points\": " << preparation->GetNumberOfRemovedPoints()
              << ", \"dropped_cells\": " << preparation->GetNumberOfDroppedCells()
              << ", \"reoriented_triangles\": " << preparation->GetNumberOfReorientedTriangles()
              << ", \"repair\": {\"mode\": " << JsonString(RepairChoices[options.Repair].Name)
              << ", \"done\": " << JsonString(repair.Done)
              << ", \"filled_holes\": " << repair.FilledHoles
              << ", \"open_boundary_loops\": " << repair.OpenBoundaryLoops
              << ", \"vertices\": " << repair.Vertices << ", \"seconds\": " << repair.Seconds << "}"
              << ", \"skeleton\": " << (options.ReportOnly ? "false" : "true");
    if (!options.ReportOnly)
    {
      std::cout << ", \"feature_points\": " << skeleton->GetNumberOfFeaturePoints()
                << ", \"branches\": " << skeleton->GetNumberOfBranches()
                << ", \"refined_branches\": " << skeleton->GetNumberOfRefinedBranches()
                << ", \"rejected_refinements\": " << skeleton->GetNumberOfRejectedRefinements()
                << ", \"skeleton_points\": " << lines->GetNumberOfPoints()
                << ", \"skeleton_lines\": " << lines->GetNumberOfLines() << ", \"ends\": " << ends
                << ", \"junctions\": " << junctions
                << ", \"inside_fraction\": " << skeleton->GetInsideFraction()
                << ", \"proxy\": {\"vertices\": " << field("ProxyVertices")
                << ", \"seconds\": " << field("ProxySeconds") << "}"
                << ", \"stage_seconds\": {\"preparation\": "
                << preparationSeconds + field("PreparationSeconds")
                << ", \"geodesic\": " << field("GeodesicSeconds")
                << ", \"mds\": " << field("MDSSeconds")
                << ", \"segmentation\": " << field("SegmentationSeconds")
                << ", \"skeleton\": " << field("SkeletonSeconds") << "}, \"warnings\": [";
      for (int i = 0; i < errors->GetNumberOfWarnings(); ++i)
      {
        std::cout << (i > 0 ? ", " : "") << JsonString(errors->GetWarning(i));
      }
      std::cout << "]";
    }
    std::cout << ", \"seconds\": " << seconds << "}\n";
    return ExitSuccess;
  }
  std::cout << options.Input << "\n"
            << "  vertices             " << preparation->GetNumberOfCleanedPoints() << "\n"
            << "  faces                " << preparation->GetNumberOfCleanedTriangles() << "\n"
            << "  components           " << preparation->GetNumberOfComponents() << "\n"
            << "  boundary loops       " << preparation->GetNumberOfBoundaryLoops() << "\n"
            << "  non-manifold edges   " << preparation->GetNumberOfNonManifoldEdges() << "\n"
            << "  Euler characteristic " << preparation->GetEulerCharacteristic() << "\n"
            << "  genus                "
            << (preparation->GetGenus() < 0 ? std::string("undefined (non-manifold)")
                                            : std::to_string(preparation->GetGenus()))
            << "\n"
            << "  removed points       " << preparation->GetNumberOfRemovedPoints() << "\n"
            << "  dropped cells        " << preparation->GetNumberOfDroppedCells() << "\n"
            << "  reoriented triangles " << preparation->GetNumberOfReorientedTriangles()
            << " (closed components wound inwards, turned round)\n"
            << "  repair               " << repair.Done << " (" << repair.FilledHoles
            << " holes filled, " << repair.OpenBoundaryLoops << " boundary loops left open, "
            << repair.Vertices << " vertices; --repair " << RepairChoices[options.Repair].Name
            << ")\n";
  if (options.ReportOnly)
  {
    std::cout << "  seconds              " << std::setprecision(3) << seconds << "\n"
              << "No skeleton computed (--report-only).\n";
    return ExitSuccess;
  }
  std::cout << "  feature points       " << skeleton->GetNumberOfFeaturePoints() << "\n"
            << "  branches             " << skeleton->GetNumberOfBranches() << "\n"
            << (options.RefineBoundaries ? "  refined rings        " +
                     std::to_string(skeleton->GetNumberOfRefinedBranches()) + " (" +
                     std::to_string(skeleton->GetNumberOfRejectedRefinements()) +
                     " kept: the cut broke the segmentation)\n"
                                         : std::string())
            << "  skeleton points      " << lines->GetNumberOfPoints() << " (" << ends << " ends, "
            << junctions << " junctions)\n"
            << "  inside the mesh      " << std::setprecision(3)
            << 100.0 * skeleton->GetInsideFraction() << "% of the skeleton\n"
            << "  proxy                "
            << (field("ProxyVertices") > 0
                   ? std::to_string(static_cast<long long>(field("ProxyVertices"))) +
                     " vertices segmented for the mesh\n"
                   : std::string("none (segmented at full resolution)\n"))
            << "  seconds              " << seconds << " (geodesic " << field("GeodesicSeconds")
            << ", MDS " << field("MDSSeconds") << ", segmentation " << field("SegmentationSeconds")
            << ", skeleton " << field("SkeletonSeconds") << ")\n";
  for (const std::string* output :
    { &options.SkeletonOutput, &options.SegmentationOutput, &options.PngOutput })
  {
    if (!output->empty())
    {
      std::cout << "  wrote                " << *output << "\n";
    }
  }
  return ExitSuccess;
}
