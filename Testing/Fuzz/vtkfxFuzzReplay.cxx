// Runs a fuzz target's LLVMFuzzerTestOneInput on files (and the files in
// folders) named on the command line, without libFuzzer: the committed seed
// corpus and every regression input, in every build (the ctest fuzz.replay.*
// tests). A crash is the test's failure.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

int main(int argc, char* argv[])
{
  std::vector<std::filesystem::path> files;
  for (int i = 1; i < argc; ++i)
  {
    const std::filesystem::path given = argv[i];
    if (std::filesystem::is_directory(given))
    {
      for (const auto& entry : std::filesystem::directory_iterator(given))
      {
        if (entry.is_regular_file())
        {
          files.push_back(entry.path());
        }
      }
    }
    else if (std::filesystem::is_regular_file(given))
    {
      files.push_back(given);
    }
    else
    {
      std::cerr << "vtkfx-fuzz-replay: " << given << ": no such file or folder\n";
      return 2;
    }
  }
  if (files.empty())
  {
    std::cerr << "vtkfx-fuzz-replay: no inputs\n";
    return 2;
  }
  for (const auto& path : files)
  {
    std::ifstream in(path, std::ios::binary);
    const std::vector<char> bytes(
      (std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // the last one named is the culprit
    std::cout << path.filename().string() << "\n" << std::flush;
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
  }
  std::cout << "vtkfx-fuzz-replay: " << files.size() << " inputs, no crash\n";
  return 0;
}
