// libFuzzer target: the TDSP graph loader (JSON). Every input must either parse into a problem whose functions are
// canonical and whose queries name existing nodes, or be refused with a one-line InputError naming the source.
// Anything else (another exception type, a crash, a sanitizer report) is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include "FuzzSupport.hpp"
#include "ompl_glider/io/TdspJson.hpp"
#include "ompl_glider/util/Error.hpp"

namespace fz = ompl::glider::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char *>(data), size);
    const std::string source = "fuzz.json";
    try
    {
        const ompl::glider::TdspProblem problem = ompl::glider::parseTdspProblem(text, source);
        const auto &graph = problem.graph;
        for (const auto &q : problem.queries)
            if (q.from >= graph.numNodes() || !std::isfinite(q.departure))
                fz::fail("accepted a query from an unknown node or with a non-finite departure");
        for (const auto &w : problem.windows)
            if (w.from >= graph.numNodes() || !(w.earliest <= w.latest))
                fz::fail("accepted a departure window from an unknown node or inverted");
    }
    catch (const ompl::glider::InputError &e)
    {
        fz::checkOneLine(e.what(), source);
    }
    return 0;
}
