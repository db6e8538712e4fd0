// SPDX-License-Identifier: BSD-3-Clause
// Runs a fuzz harness's LLVMFuzzerTestOneInput on files, without libFuzzer: how ctest replays the
// seed corpora and the regression files of the fuzzers in every build (a crash fails the test).
//
// usage: FuzzReplayNAME FILE|DIRECTORY...
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace
{

int Replay(const std::filesystem::path& path)
{
  std::ifstream stream(path, std::ios::binary);
  const std::vector<char> bytes(
    (std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  return 1;
}

} // namespace

int main(int argc, char* argv[])
{
  int count = 0;
  for (int i = 1; i < argc; ++i)
  {
    const std::filesystem::path argument = argv[i];
    if (std::filesystem::is_directory(argument))
    {
      for (const auto& entry : std::filesystem::directory_iterator(argument))
      {
        if (entry.is_regular_file())
        {
          count += Replay(entry.path());
        }
      }
    }
    else if (std::filesystem::is_regular_file(argument))
    {
      count += Replay(argument);
    }
  }
  std::cout << "replayed " << count << " inputs\n";
  return count > 0 ? 0 : 1;
}
