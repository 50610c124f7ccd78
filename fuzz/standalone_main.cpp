// Runs a fuzz target over files, without libFuzzer: how ctest replays the seed corpus and
// every kept crash (fuzz/corpus/<target>/) in the ordinary and the sanitizer builds.
//   fuzz_length FILE_OR_FOLDER...
#include "fuzz.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    namespace fs = std::filesystem;
    std::size_t runs = 0;
    auto run = [&](const fs::path& file) {
        std::ifstream in(file, std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        const std::string bytes = s.str();
        LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
        ++runs;
    };
    for (int i = 1; i < argc; ++i) {
        if (fs::is_directory(argv[i])) {
            std::vector<fs::path> files;
            for (const auto& e : fs::directory_iterator(argv[i])) {
                files.push_back(e.path());
            }
            std::sort(files.begin(), files.end());
            for (const auto& f : files) {
                run(f);
            }
        } else {
            run(argv[i]);
        }
    }
    std::printf("%zu inputs, no property failed\n", runs);
    return runs > 0 ? 0 : 1;
}
