// Run a tutorial's tiny case as a user would: the tutorial and etc/ (bashrc, which its Allrun
// sources, RunFunctions and the segment tables) copied into a fresh tree, the build's
// executables first on PATH, `./Allrun -tiny` in the copy (which cleans it first).
#pragma once

#include "testHelpers.hpp"

#include <cstdlib>
#include <filesystem>
#include <string>

namespace aqua::test
{

struct TinyTutorialRun
{
    std::filesystem::path caseDir;
    CommandResult result;
};

//- Copy tutorials/<name> (e.g. "swimming/sculling") under `dir` and run its Allrun -tiny there.
inline TinyTutorialRun runTinyTutorial(const std::filesystem::path& dir, const std::string& name)
{
    namespace fs = std::filesystem;
    const fs::path src = fs::path(AQUA_SOURCE_DIR);
    const fs::path c = dir / "tutorials" / name;
    fs::create_directories(c.parent_path());
    fs::copy(src / "etc", dir / "etc", fs::copy_options::recursive);
    // the tutorial without the run folders a user's runs left in it (run/, run.coarse/, ...)
    fs::create_directories(c);
    for (const auto& e : fs::directory_iterator(src / "tutorials" / name))
    {
        if (e.is_directory() && e.path().filename().string().rfind("run", 0) == 0) continue;
        fs::copy(e.path(), c / e.path().filename(), fs::copy_options::recursive);
    }
    const std::string path = std::string(AQUA_BIN_DIR) + ":" + (dir / "bin").string() + ":" + std::getenv("PATH");
    return {c, run("cd " + c.string() + " && PATH='" + path + "' ./Allrun -tiny")};
}

} // namespace aqua::test
