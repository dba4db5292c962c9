// Box plots of a comparison: `pathlab-plot` (Qt Charts, offscreen) draws them from results.csv. It is a
// separate program because Qt's GUI module links libOpenGL, which must not share a process with OSMesa.
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "pathlab/core/Comparison.h"
#include "pathlab/core/Error.h"

namespace pathlab::cli
{

namespace fs = std::filesystem;

fs::path plotProgram()
{
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::path() : self.parent_path() / "pathlab-plot";
}

double writePlots(const fs::path &out, const core::ComparisonSpec &, const std::vector<std::string> &,
                  const std::vector<core::RunRecord> &)
{
    const auto start = std::chrono::steady_clock::now();
    const fs::path program = plotProgram();
    if (program.empty() || !fs::exists(program))
    {
        std::fprintf(stderr, "pathlab compare: plots not drawn: %s is missing (PathLab was built without Qt)\n",
                     program.c_str());
        return 0.0;
    }
    const fs::path plots = out / "plots";
    fs::create_directories(plots);
    std::fflush(stdout);
    pid_t pid = ::fork();
    if (pid == 0)
    {
        const std::string csv = (out / "results.csv").string(), dir = plots.string();
        ::execl(program.c_str(), program.c_str(), csv.c_str(), dir.c_str(), static_cast<char *>(nullptr));
        std::_Exit(127);
    }
    int status = 0;
    if (pid < 0 || ::waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw core::Error(program.string() + " failed to draw the plots into " + plots.string());
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace pathlab::cli
