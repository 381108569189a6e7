// The layers build on each other one way (cas <- reduce <- realize/lfr <- realize/check <-
// realize/driver <- realize/export, realize/draw <- realize/report <- realize/cli, realize/python),
// reduce/internal stays inside reduce/, and no library header carries JSON or command-line types
// (the reports' JSON schema, shared by the program and the Python module, is not the library's).
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <regex>

namespace {

struct Layer {
    std::string folder;
    std::vector<std::string> mayInclude;  // project folders this layer may include from
    bool library = true;                  // installed: its headers carry no JSON or command-line types
};

}  // namespace

TEST_CASE("nothing lower includes anything higher", "[docs][layers]") {
    const std::vector<Layer> layers{
        {"cas", {"cas/"}},
        {"reduce", {"cas/", "reduce/"}},
        {"realize/lfr", {"cas/", "reduce/", "realize/lfr/"}},
        {"realize/check", {"cas/", "reduce/", "realize/lfr/", "realize/check/"}},
        {"realize/driver", {"cas/", "reduce/", "realize/lfr/", "realize/check/", "realize/driver/"}},
        {"realize/export", {"cas/", "reduce/", "realize/lfr/", "realize/check/", "realize/export/"}},
        {"realize/draw",
         {"cas/", "reduce/", "realize/lfr/", "realize/check/", "realize/driver/", "realize/export/", "realize/draw/"}},
        {"realize/report",
         {"cas/", "reduce/", "realize/lfr/", "realize/check/", "realize/driver/", "realize/export/", "realize/report/"},
         false},
        // The program and the Python module each on the reports; Python not on the program.
        {"realize/python",
         {"cas/", "reduce/", "realize/lfr/", "realize/check/", "realize/driver/", "realize/export/", "realize/report/"},
         false},
        {"realize/cli",
         {"cas/", "reduce/", "realize/lfr/", "realize/check/", "realize/driver/", "realize/export/", "realize/draw/",
          "realize/report/", "realize/cli/"},
         false},
    };
    const std::regex include(R"(#include\s+"([^"]+)\")"), thirdParty(R"(#include\s+<(nlohmann|CLI)/)");
    std::size_t files = 0;
    for (const auto& layer : layers) {
        for (const auto& entry :
             std::filesystem::recursive_directory_iterator(std::string(LFRC_SOURCE_DIR) + "/" + layer.folder)) {
            const std::string path = entry.path().string();
            if (entry.path().extension() != ".cpp" && entry.path().extension() != ".hpp") continue;
            ++files;
            std::ifstream in(path);
            const bool header = entry.path().extension() == ".hpp";
            for (std::string line; std::getline(in, line);) {
                std::smatch m;
                INFO(path << ": " << line);
                if (header && layer.library) CHECK_FALSE(std::regex_search(line, thirdParty));
                if (!std::regex_search(line, m, include)) continue;
                // Project headers by the paths they are installed at: lfrc/cas/..., never cas/... (an
                // include root of generic folder names).
                CHECK(std::string(m[1]).rfind("lfrc/", 0) == 0);
                const std::string target = std::string(m[1]).substr(std::string("lfrc/").size());
                const bool allowed =
                    std::any_of(layer.mayInclude.begin(), layer.mayInclude.end(),
                                [&](const std::string& prefix) { return target.rfind(prefix, 0) == 0; });
                CHECK(allowed);
                if (header && target.rfind("reduce/internal/", 0) == 0)
                    CHECK(path.find("/reduce/internal/") != std::string::npos);  // internals stay internal
            }
        }
    }
    CHECK(files > 40);
}
