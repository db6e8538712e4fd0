// SPDX-License-Identifier: BSD-3-Clause
// OutputFileSet: the outputs of one run are renamed over their targets together or not at all.
// A set that is not committed leaves nothing; a rename that fails part way (a target that became
// a folder meanwhile) undoes the renames before it, the files they replaced restored.
// usage: TestOutputFile WORK_DIR
#include "MeshSkeletonTestUtilities.h"
#include "OutputFile.h"

#include <dirent.h>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

namespace
{

using meshskeleton::testing::Checker;

std::string Read(const std::string& path)
{
  std::ifstream stream(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>());
}

void Write(const std::string& path, const std::string& text)
{
  std::ofstream(path, std::ios::binary) << text;
}

/// The names in `folder` (without "." and "..").
std::set<std::string> Listing(const std::string& folder)
{
  std::set<std::string> names;
  if (DIR* directory = ::opendir(folder.c_str()))
  {
    while (const dirent* entry = ::readdir(directory))
    {
      const std::string name = entry->d_name;
      if (name != "." && name != "..")
      {
        names.insert(name);
      }
    }
    ::closedir(directory);
  }
  return names;
}

/// An empty folder `path` (its files and empty subfolders removed).
void EmptyFolder(const std::string& path)
{
  ::mkdir(path.c_str(), 0777);
  for (const std::string& name : Listing(path))
  {
    const std::string entry = path + "/" + name;
    if (::unlink(entry.c_str()) != 0)
    {
      for (const std::string& inner : Listing(entry))
      {
        ::unlink((entry + "/" + inner).c_str());
      }
      ::rmdir(entry.c_str());
    }
  }
}

} // namespace

int main(int argc, char* argv[])
{
  Checker check("TestOutputFile");
  if (!check.True("a work folder given", argc == 2))
  {
    return check.Result();
  }
  const std::string work = argv[1];
  ::mkdir(work.c_str(), 0777);

  // Committed: both targets replaced or created, no temporary file left.
  {
    const std::string folder = work + "/commit";
    EmptyFolder(folder);
    Write(folder + "/a.txt", "old a");
    {
      meshskeleton::OutputFileSet outputs;
      meshskeleton::OutputFile* a = outputs.Add(folder + "/a.txt");
      meshskeleton::OutputFile* b = outputs.Add(folder + "/b.txt");
      if (check.True("committed: temporary files made", a && b, outputs.GetError()))
      {
        Write(a->GetTemporaryPath(), "new a");
        Write(b->GetTemporaryPath(), "new b");
        check.True("committed: before the commit the target keeps its content",
          Read(folder + "/a.txt") == "old a");
        check.True("committed: Commit succeeds", outputs.Commit(), outputs.GetError());
      }
    }
    check.True("committed: both written",
      Read(folder + "/a.txt") == "new a" && Read(folder + "/b.txt") == "new b");
    check.True("committed: nothing else in the folder",
      Listing(folder) == std::set<std::string>{ "a.txt", "b.txt" });
  }

  // Not committed (a later output failed): nothing new, the existing file as it was.
  {
    const std::string folder = work + "/abandoned";
    EmptyFolder(folder);
    Write(folder + "/a.txt", "old a");
    {
      meshskeleton::OutputFileSet outputs;
      meshskeleton::OutputFile* a = outputs.Add(folder + "/a.txt");
      meshskeleton::OutputFile* b = outputs.Add(folder + "/b.txt");
      if (check.True("abandoned: temporary files made", a && b, outputs.GetError()))
      {
        Write(a->GetTemporaryPath(), "new a");
      }
    }
    check.True("abandoned: the existing file kept", Read(folder + "/a.txt") == "old a");
    check.True(
      "abandoned: nothing else in the folder", Listing(folder) == std::set<std::string>{ "a.txt" });
  }

  // A rename that fails part way: the second target is a non-empty folder by the time of the
  // commit. The first, renamed already, is undone: its old content back.
  {
    const std::string folder = work + "/undone";
    EmptyFolder(folder);
    Write(folder + "/a.txt", "old a");
    {
      meshskeleton::OutputFileSet outputs;
      meshskeleton::OutputFile* a = outputs.Add(folder + "/a.txt");
      meshskeleton::OutputFile* b = outputs.Add(folder + "/b.txt");
      meshskeleton::OutputFile* c = outputs.Add(folder + "/c.txt");
      if (check.True("undone: temporary files made", a && b && c, outputs.GetError()))
      {
        Write(a->GetTemporaryPath(), "new a");
        Write(b->GetTemporaryPath(), "new b");
        Write(c->GetTemporaryPath(), "new c");
        ::mkdir((folder + "/b.txt").c_str(), 0777);
        Write(folder + "/b.txt/inside", "x");
        check.True("undone: Commit fails", !outputs.Commit());
        check.True("undone: the error names the target",
          outputs.GetError().find("b.txt") != std::string::npos, outputs.GetError());
      }
    }
    check.True("undone: the replaced file restored", Read(folder + "/a.txt") == "old a");
    check.True("undone: no file of the set left, no backup, no temporary file",
      Listing(folder) == std::set<std::string>{ "a.txt", "b.txt" });
  }
  return check.Result();
}
