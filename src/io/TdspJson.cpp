#include "ompl_glider/io/TdspJson.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <unordered_map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <utility>
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            using Json = nlohmann::json;
            using OrderedJson = nlohmann::ordered_json;

            /** A character iterator that counts the newlines it has passed, so that SAX events know their line. */
            struct LineCountingIterator
            {
                using iterator_category = std::input_iterator_tag;
                using value_type = char;
                using difference_type = std::ptrdiff_t;
                using pointer = const char *;
                using reference = const char &;

                const char *p;
                std::size_t *line;

                reference operator*() const { return *p; }
                LineCountingIterator &operator++()
                {
                    if (*p == '\n')
                        ++*line;
                    ++p;
                    return *this;
                }
                bool operator==(const LineCountingIterator &o) const { return p == o.p; }
                bool operator!=(const LineCountingIterator &o) const { return p != o.p; }
            };

            /** SAX pass recording the line where each top-level value and each element of a top-level array
                starts, keyed like the error messages ("edges", "edges[3]"). */
            class LineRecorder : public nlohmann::json_sax<Json>
            {
            public:
                LineRecorder(const std::size_t &line, std::unordered_map<std::string, std::size_t> &lines)
                    : line_(line), lines_(lines)
                {
                }
                bool null() override { return value(); }
                bool boolean(bool) override { return value(); }
                bool number_integer(number_integer_t) override { return value(); }
                bool number_unsigned(number_unsigned_t) override { return value(); }
                bool number_float(number_float_t, const string_t &) override { return value(); }
                bool string(string_t &) override { return value(); }
                bool binary(binary_t &) override { return value(); }
                bool start_object(std::size_t) override
                {
                    value();
                    stack_.push_back({false, 0, {}});
                    return true;
                }
                bool key(string_t &k) override
                {
                    stack_.back().key = k;
                    return true;
                }
                bool end_object() override
                {
                    stack_.pop_back();
                    return true;
                }
                bool start_array(std::size_t) override
                {
                    value();
                    stack_.push_back({true, 0, {}});
                    return true;
                }
                bool end_array() override
                {
                    stack_.pop_back();
                    return true;
                }
                bool parse_error(std::size_t, const std::string &, const nlohmann::detail::exception &) override
                {
                    return false;
                }

            private:
                struct Frame
                {
                    bool array;
                    std::size_t index;
                    std::string key;
                };

                bool value()
                {
                    if (stack_.size() == 1 && !stack_[0].array)
                        lines_.emplace(stack_[0].key, line_);
                    else if (stack_.size() == 2 && !stack_[0].array && stack_[1].array)
                        lines_.emplace(stack_[0].key + "[" + std::to_string(stack_[1].index) + "]", line_);
                    if (!stack_.empty() && stack_.back().array)
                        ++stack_.back().index;
                    return true;
                }

                const std::size_t &line_;
                std::unordered_map<std::string, std::size_t> &lines_;
                std::vector<Frame> stack_;
            };

            /** Error context: the file, the line where the element starts and its key path. */
            struct Where
            {
                const std::string &source;
                std::string key;
                const std::unordered_map<std::string, std::size_t> *lines{nullptr};

                [[noreturn]] void fail(const std::string &problem) const
                {
                    std::string line;
                    if (lines)
                    {
                        // The key path of an element starts with its container's key path ("edges[3] (a -> b)").
                        const std::string element = key.substr(0, key.find(' '));
                        auto it = lines->find(element);
                        if (it != lines->end())
                            line = std::to_string(it->second) + ": ";
                    }
                    throw InputError(source + ":" + (line.empty() ? " " : line) + key + ": " + problem);
                }
            };

            void checkKeys(const Json &object, const Where &where, std::initializer_list<const char *> allowed)
            {
                if (!object.is_object())
                    where.fail("must be an object");
                for (const auto &item : object.items())
                {
                    bool known = false;
                    for (const char *k : allowed)
                        known = known || item.key() == k;
                    if (!known)
                        where.fail("unknown key '" + item.key() + "'");
                }
            }

            const Json &require(const Json &object, const char *key, const Where &where)
            {
                auto it = object.find(key);
                if (it == object.end())
                    where.fail(std::string("missing key '") + key + "'");
                return *it;
            }

            double number(const Json &value, const Where &where, const std::string &what)
            {
                if (!value.is_number())
                    where.fail(what + " must be a number");
                const double x = value.get<double>();
                if (!std::isfinite(x))
                    where.fail(what + " is not finite");
                return x;
            }

            double time(const Json &value, const Where &where, const std::string &what)
            {
                const double t = number(value, where, what);
                if (t < 0.0)
                    where.fail(what + " is negative (" + value.dump() + "); times start at 0");
                return t;
            }

            std::size_t node(const TimeDependentGraph &graph, const Json &value, const Where &where,
                             const std::string &what)
            {
                if (!value.is_string())
                    where.fail(what + " must be a node name (string)");
                auto n = graph.findNode(value.get<std::string>());
                if (!n)
                    where.fail(what + ": unknown node '" + value.get<std::string>() + "'");
                return *n;
            }

            const Json &array(const Json &object, const char *key, const Where &where, bool required)
            {
                static const Json empty = Json::array();
                if (!required && !object.contains(key))
                    return empty;
                const Json &a = require(object, key, where);
                if (!a.is_array())
                    Where{where.source, key, where.lines}.fail("must be an array");
                return a;
            }

            /** The value written for a number: 15 significant digits. */
            double present(double x)
            {
                char buffer[32];
                std::snprintf(buffer, sizeof buffer, "%.15g", x);
                return std::strtod(buffer, nullptr);
            }

            OrderedJson presentNumber(double x)
            {
                return x == PiecewiseConstant::infinity ? OrderedJson(nullptr) : OrderedJson(present(x));
            }

            /** Pieces from t = 0 on, with rounded times; a piece that rounding leaves empty is dropped and equal
                neighbours (after rounding) merged, so the written times stay strictly ascending. */
            template <typename Label, typename Write>
            void writePieces(const std::vector<double> &times, const std::vector<Label> &labels, Label none,
                             OrderedJson &timesOut, OrderedJson &labelsOut, Write write)
            {
                std::vector<double> t;
                std::vector<Label> l;
                auto push = [&](double time, Label label)
                {
                    if (!t.empty() && t.back() == time)
                    {
                        t.pop_back();
                        l.pop_back();
                    }
                    if (!l.empty() && l.back() == label)
                        return;
                    t.push_back(time);
                    l.push_back(label);
                };
                // Before the first breakpoint the function is undefined, which the file spells as null from 0.
                std::size_t i = 0;
                while (i + 1 < times.size() && times[i + 1] <= 0.0)
                    ++i;
                push(0.0, times.empty() || times[0] > 0.0 ? none : labels[i]);
                for (std::size_t j = times.empty() || times[0] > 0.0 ? 0 : i + 1; j < times.size(); ++j)
                    push(present(times[j]), labels[j]);
                timesOut = OrderedJson::array();
                labelsOut = OrderedJson::array();
                for (std::size_t j = 0; j < t.size(); ++j)
                {
                    timesOut.push_back(t[j]);
                    labelsOut.push_back(write(l[j]));
                }
            }
        }  // namespace

        TdspProblem parseTdspProblem(const std::string &text, const std::string &source)
        {
            Json doc;
            try
            {
                doc = Json::parse(text);
            }
            catch (const Json::exception &e)  // parse_error, and out_of_range for a number like 1e999
            {
                std::string what = e.what();
                const auto bracket = what.find("] ");
                throw InputError(source + ": " + (bracket == std::string::npos ? what : what.substr(bracket + 2)));
            }
            std::unordered_map<std::string, std::size_t> lines;
            {
                std::size_t line = 1;
                LineRecorder recorder(line, lines);
                Json::sax_parse(LineCountingIterator{text.data(), &line},
                                LineCountingIterator{text.data() + text.size(), &line}, &recorder);
            }
            const auto *L = &lines;
            const Where top{source, "(top level)", L};
            checkKeys(doc, top, {"nodes", "goals", "edges", "queries", "departure_windows"});

            TdspProblem problem;
            auto &graph = problem.graph;
            const Json &nodes = array(doc, "nodes", top, true);
            if (nodes.empty())
                Where{source, "nodes", L}.fail("no nodes");
            for (std::size_t i = 0; i < nodes.size(); ++i)
            {
                const Where w{source, "nodes[" + std::to_string(i) + "]", L};
                if (!nodes[i].is_string())
                    w.fail("must be a string");
                if (graph.findNode(nodes[i].get<std::string>()))
                    w.fail("node '" + nodes[i].get<std::string>() + "' is listed twice");
                graph.addNode(nodes[i].get<std::string>());
            }

            const Json &goals = array(doc, "goals", top, true);
            if (goals.empty())
                Where{source, "goals", L}.fail("no goals");
            for (std::size_t i = 0; i < goals.size(); ++i)
                graph.addGoal(node(graph, goals[i], Where{source, "goals[" + std::to_string(i) + "]", L}, "goal"));

            const Json &edges = array(doc, "edges", top, true);
            for (std::size_t i = 0; i < edges.size(); ++i)
            {
                const Json &e = edges[i];
                Where w{source, "edges[" + std::to_string(i) + "]", L};
                checkKeys(e, w, {"from", "to", "times", "values"});
                const Json &fromName = require(e, "from", w), &toName = require(e, "to", w);
                if (fromName.is_string() && toName.is_string())
                    w.key += " (" + fromName.get<std::string>() + " -> " + toName.get<std::string>() + ")";
                const std::size_t from = node(graph, fromName, w, "from");
                const std::size_t to = node(graph, toName, w, "to");
                const Json &times = require(e, "times", w);
                const Json &values = require(e, "values", w);
                if (!times.is_array() || !values.is_array())
                    w.fail("times and values must be arrays");
                if (times.empty())
                    w.fail("times is empty");
                if (times.size() != values.size())
                    w.fail(std::to_string(times.size()) + " times but " + std::to_string(values.size()) + " values");
                std::vector<double> t(times.size()), v(values.size());
                for (std::size_t k = 0; k < times.size(); ++k)
                {
                    t[k] = time(times[k], w, "times[" + std::to_string(k) + "]");
                    if (k > 0 && !(t[k - 1] < t[k]))
                        w.fail("times not strictly ascending at times[" + std::to_string(k) + "] (" +
                               times[k - 1].dump() + " then " + times[k].dump() + ")");
                    if (values[k].is_null())
                        v[k] = PiecewiseConstant::infinity;
                    else
                    {
                        v[k] = number(values[k], w, "values[" + std::to_string(k) + "]");
                        if (!(v[k] > 0.0))
                            w.fail("values[" + std::to_string(k) + "] = " + values[k].dump() +
                                   ": travel times must be > 0 (null = not traversable)");
                    }
                }
                graph.addEdge(from, to, PiecewiseConstant(std::move(t), std::move(v)));
            }

            const Json &queries = array(doc, "queries", top, false);
            for (std::size_t i = 0; i < queries.size(); ++i)
            {
                const Where w{source, "queries[" + std::to_string(i) + "]", L};
                checkKeys(queries[i], w, {"from", "departure"});
                problem.queries.push_back({node(graph, require(queries[i], "from", w), w, "from"),
                                           time(require(queries[i], "departure", w), w, "departure")});
            }

            const Json &windows = array(doc, "departure_windows", top, false);
            for (std::size_t i = 0; i < windows.size(); ++i)
            {
                const Where w{source, "departure_windows[" + std::to_string(i) + "]", L};
                checkKeys(windows[i], w, {"from", "earliest", "latest"});
                TdspWindow window{node(graph, require(windows[i], "from", w), w, "from"),
                                  time(require(windows[i], "earliest", w), w, "earliest"),
                                  time(require(windows[i], "latest", w), w, "latest")};
                if (window.latest < window.earliest)
                    w.fail("latest is before earliest");
                problem.windows.push_back(window);
            }
            return problem;
        }

        TdspProblem readTdspProblem(const std::string &path)
        {
            std::ifstream in(path, std::ios::binary);
            if (!in)
                throw InputError(path + ": cannot read the graph file");
            std::stringstream ss;
            ss << in.rdbuf();
            return parseTdspProblem(ss.str(), path);
        }

        std::string writeTdspResult(const TdspProblem &problem, const PfTdspSolver &solver, double solveSeconds)
        {
            const auto &graph = problem.graph;
            OrderedJson out;
            out["converged"] = solver.converged();
            out["iterations"] = solver.iterations();
            out["solve_seconds"] = std::round(solveSeconds * 1e6) / 1e6;

            OrderedJson travel = OrderedJson::object(), policy = OrderedJson::object();
            for (std::size_t s = 0; s < graph.numNodes(); ++s)
            {
                const auto &f = solver.travelTime(s);
                OrderedJson t, v;
                std::vector<double> values(f.values());
                for (double &x : values)
                    x = x == PiecewiseConstant::infinity ? x : present(x);
                writePieces(f.times(), values, PiecewiseConstant::infinity, t, v,
                            [](double x) { return presentNumber(x); });
                travel[graph.name(s)] = {{"times", std::move(t)}, {"values", std::move(v)}};

                const auto &p = solver.policy(s);
                OrderedJson pt, next;
                writePieces(p.times, p.edges, -1L, pt, next,
                            [&](long e) {
                                return e < 0 ? OrderedJson(nullptr)
                                             : OrderedJson(graph.name(graph.edge(static_cast<std::size_t>(e)).to));
                            });
                policy[graph.name(s)] = {{"times", std::move(pt)}, {"next", std::move(next)}};
            }
            out["travel_time"] = std::move(travel);
            out["policy"] = std::move(policy);

            OrderedJson queries = OrderedJson::array();
            for (const auto &q : problem.queries)
            {
                const TdspPath path = solver.path(q.from, q.departure);
                OrderedJson answer;
                answer["from"] = graph.name(q.from);
                answer["departure"] = present(q.departure);
                answer["travel_time"] = presentNumber(solver.travelTime(q.from)(q.departure));
                answer["arrival"] = path.times.empty() ? OrderedJson(nullptr) : OrderedJson(present(path.times.back()));
                OrderedJson nodes = OrderedJson::array(), times = OrderedJson::array();
                for (std::size_t i = 0; i < path.nodes.size(); ++i)
                {
                    nodes.push_back(graph.name(path.nodes[i]));
                    times.push_back(present(path.times[i]));
                }
                answer["path"] = std::move(nodes);
                answer["times"] = std::move(times);
                queries.push_back(std::move(answer));
            }
            out["queries"] = std::move(queries);

            OrderedJson windows = OrderedJson::array();
            for (const auto &w : problem.windows)
            {
                const TdspDeparture best = solver.bestDeparture(w.from, w.earliest, w.latest);
                const bool reachable = best.travelTime != PiecewiseConstant::infinity;
                OrderedJson answer;
                answer["from"] = graph.name(w.from);
                answer["earliest"] = present(w.earliest);
                answer["latest"] = present(w.latest);
                answer["best_departure"] = reachable ? OrderedJson(present(best.departure)) : OrderedJson(nullptr);
                answer["travel_time"] = presentNumber(best.travelTime);
                windows.push_back(std::move(answer));
            }
            out["departure_windows"] = std::move(windows);
            return out.dump(2) + "\n";
        }
    }  // namespace glider
}  // namespace ompl
