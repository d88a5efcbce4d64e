#include "ompl_glider/io/Plots.hpp"
#include <sys/wait.h>
#include <unistd.h>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace ompl
{
    namespace glider
    {
        namespace
        {
            std::string shellQuote(const std::string &text)
            {
                std::string out = "'";
                for (char c : text)
                    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
                return out + "'";
            }

            // Runs a shell command; returns its exit status and its combined output.
            int run(const std::string &command, std::string &output)
            {
                FILE *pipe = popen((command + " 2>&1").c_str(), "r");
                if (!pipe)
                    return -1;
                std::array<char, 4096> buffer{};
                while (std::fgets(buffer.data(), buffer.size(), pipe))
                    output += buffer.data();
                const int status = pclose(pipe);
                return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
            }

            std::string python()
            {
                if (access("/usr/bin/python3", X_OK) == 0)
                    return "/usr/bin/python3";
                std::string out;
                return run("command -v python3", out) == 0 ? std::string("python3") : std::string();
            }

            // Where the ompl_glider package lives, to prepend to PYTHONPATH ("" = rely on Python's own path).
            std::string packageDir()
            {
                namespace fs = std::filesystem;
                if (const char *env = std::getenv("OMPL_GLIDER_PYTHONPATH"))
                    return env;
                std::error_code ec;
                const fs::path source(OMPL_GLIDER_SOURCE_DIR);
                if (fs::is_regular_file(source / "ompl_glider" / "plots.py", ec))
                    return source.string();
                return {};
            }

            std::string lastLine(const std::string &text)
            {
                std::istringstream in(text);
                std::string line, last;
                while (std::getline(in, line))
                    if (!line.empty())
                        last = line;
                return last;
            }
        }  // namespace

        PlotOutcome plotResult(const std::string &resultPath, const std::string &outDir)
        {
            PlotOutcome outcome;
            const std::string interpreter = python();
            if (interpreter.empty())
            {
                outcome.message = "plots skipped: python3 not found";
                return outcome;
            }
            const std::string dir = packageDir();
            const std::string env =
                dir.empty() ? std::string() : "PYTHONPATH=" + shellQuote(dir) + "${PYTHONPATH:+:$PYTHONPATH} ";
            std::string probe;
            if (run(env + "MPLBACKEND=Agg " + interpreter + " -c 'import matplotlib, ompl_glider.plots'", probe) != 0)
            {
                outcome.message = "plots skipped: " + lastLine(probe) + " (install python3-matplotlib)";
                return outcome;
            }
            outcome.available = true;
            std::string output;
            const int status = run(env + "MPLBACKEND=Agg " + interpreter + " -m ompl_glider plot " +
                                       shellQuote(resultPath) + " --out " + shellQuote(outDir),
                                   output);
            std::istringstream lines(output);
            std::string line;
            while (std::getline(lines, line))
                if (line.size() > 4 && line.compare(line.size() - 4, 4, ".png") == 0)
                    outcome.files.push_back(line);
            outcome.ok = status == 0;
            if (!outcome.ok)
                outcome.message = "plots failed: " + lastLine(output);
            return outcome;
        }
    }  // namespace glider
}  // namespace ompl
