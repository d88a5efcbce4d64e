#include "YamlReader.hpp"

#include <nlohmann/json.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <regex>
#include <set>
#include <sstream>
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            int lineOf(const YAML::Node &node, int fallback)
            {
                const YAML::Mark mark = node.Mark();
                return mark.is_null() || mark.line < 0 ? fallback : mark.line + 1;
            }

            std::string kindOf(const YAML::Node &node)
            {
                if (node.IsMap())
                    return "a mapping";
                if (node.IsSequence())
                    return "a list";
                if (node.IsNull())
                    return "nothing";
                return "'" + node.Scalar() + "'";
            }

            std::size_t editDistance(const std::string &a, const std::string &b)
            {
                std::vector<std::size_t> row(b.size() + 1);
                for (std::size_t j = 0; j <= b.size(); ++j)
                    row[j] = j;
                for (std::size_t i = 1; i <= a.size(); ++i)
                {
                    std::size_t diagonal = row[0];
                    row[0] = i;
                    for (std::size_t j = 1; j <= b.size(); ++j)
                    {
                        const std::size_t up = row[j];
                        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
                        diagonal = up;
                    }
                }
                return row[b.size()];
            }

            std::string join(std::initializer_list<const char *> words)
            {
                std::string out;
                for (const char *w : words)
                    out += (out.empty() ? "" : ", ") + std::string(w);
                return out;
            }

            const std::regex &integerPattern()
            {
                static const std::regex pattern("[-+]?[0-9]+");
                return pattern;
            }

            const std::regex &floatPattern()
            {
                static const std::regex pattern(R"([-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?)");
                return pattern;
            }

            const std::regex &nonFinitePattern()
            {
                static const std::regex pattern(R"([-+]?\.?(inf|Inf|INF|infinity|Infinity|nan|NaN|NAN))");
                return pattern;
            }

            nlohmann::json toJson(const YAML::Node &node)
            {
                if (node.IsMap())
                {
                    nlohmann::json object = nlohmann::json::object();
                    for (const auto &kv : node)
                        object[kv.first.Scalar()] = toJson(kv.second);
                    return object;
                }
                if (node.IsSequence())
                {
                    nlohmann::json array = nlohmann::json::array();
                    for (const auto &item : node)
                        array.push_back(toJson(item));
                    return array;
                }
                if (!node.IsScalar())
                    return nullptr;
                const std::string &s = node.Scalar();
                if (node.Tag() == "!")  // quoted: always text
                    return s;
                if (s == "~" || s == "null" || s == "Null" || s == "NULL")
                    return nullptr;
                if (s == "true" || s == "True" || s == "TRUE")
                    return true;
                if (s == "false" || s == "False" || s == "FALSE")
                    return false;
                if (std::regex_match(s, integerPattern()))
                {
                    try
                    {
                        return std::stoll(s);
                    }
                    catch (const std::exception &)
                    {
                        return std::stod(s);
                    }
                }
                if (std::regex_match(s, floatPattern()))
                    return std::stod(s);
                return s;
            }

        }  // namespace

        YamlValue::YamlValue(YAML::Node node, std::string path, std::shared_ptr<YamlOrigin> origin)
            : node_(std::move(node)), path_(std::move(path)), line_(lineOf(node_, 1)), origin_(std::move(origin))
        {
        }

        YamlValue YamlValue::parseDocument(const std::string &text, std::shared_ptr<YamlOrigin> origin)
        {
            YAML::Node root;
            try
            {
                root = YAML::Load(text);
            }
            catch (const YAML::ParserException &e)
            {
                throw InputError(origin->name + ":" + std::to_string(e.mark.line + 1) + ": syntax error: " + e.msg);
            }
            catch (const YAML::Exception &e)
            {
                throw InputError(origin->name + ":1: cannot read: " + e.msg);
            }
            if (!root || root.IsNull())
                throw InputError(origin->name + ":1: the file is empty (expected a mapping of scenario keys)");
            if (!root.IsMap())
                throw InputError(origin->name + ":" + std::to_string(lineOf(root, 1)) +
                                 ": expected a mapping of scenario keys, got " + kindOf(root));
            return YamlValue(root, "", std::move(origin));
        }

        std::string YamlValue::where() const
        {
            std::string out = origin_->name + ":" + std::to_string(line_) + ": ";
            if (!path_.empty())
                out += "key '" + path_ + "': ";
            return out;
        }

        void YamlValue::fail(const std::string &problem) const
        {
            throw InputError(where() + problem);
        }

        void YamlValue::allowOnly(std::initializer_list<const char *> allowed) const
        {
            if (!node_.IsMap())
                fail("expected a mapping, got " + kindOf(node_));
            std::set<std::string> seen;
            for (const auto &kv : node_)
            {
                const std::string key = kv.first.Scalar();
                const std::string path = path_.empty() ? key : path_ + "." + key;
                const YamlValue at(kv.first, path, origin_);
                if (!seen.insert(key).second)
                    at.fail("duplicate key");
                if (std::find_if(allowed.begin(), allowed.end(), [&](const char *a) { return key == a; }) !=
                    allowed.end())
                    continue;
                std::string best;
                std::size_t bestDistance = 3;
                for (const char *a : allowed)
                {
                    // A key given without its unit suffix ("heading" for "heading_deg") counts as a near miss.
                    const std::string candidate(a);
                    const bool unitless = candidate.rfind(key + "_", 0) == 0;
                    const std::size_t d = unitless ? 1 : editDistance(key, candidate);
                    if (d < bestDistance)
                    {
                        bestDistance = d;
                        best = a;
                    }
                }
                at.fail("unknown key" +
                        (best.empty() ? " (known here: " + join(allowed) + ")" : " (did you mean '" + best + "'?)"));
            }
        }

        std::optional<YamlValue> YamlValue::get(const std::string &key) const
        {
            if (!node_.IsMap())
                fail("expected a mapping, got " + kindOf(node_));
            for (const auto &kv : node_)
                if (kv.first.Scalar() == key)
                {
                    if (kv.second.IsNull())
                        return std::nullopt;
                    YamlValue child(kv.second, path_.empty() ? key : path_ + "." + key, origin_);
                    child.line_ = lineOf(kv.first, line_);
                    origin_->lines[child.path_] = child.line_;
                    return child;
                }
            return std::nullopt;
        }

        YamlValue YamlValue::at(const std::string &key) const
        {
            YamlValue stand(node_, path_.empty() ? key : path_ + "." + key, origin_);
            stand.line_ = line_;
            return stand;
        }

        YamlValue YamlValue::require(const std::string &key) const
        {
            auto child = get(key);
            if (!child)
                at(key).fail("missing (required)");
            return *child;
        }

        std::vector<std::pair<std::string, YamlValue>> YamlValue::entries() const
        {
            if (!node_.IsMap())
                fail("expected a mapping, got " + kindOf(node_));
            std::vector<std::pair<std::string, YamlValue>> out;
            for (const auto &kv : node_)
            {
                const std::string key = kv.first.Scalar();
                YamlValue child(kv.second, path_.empty() ? key : path_ + "." + key, origin_);
                child.line_ = lineOf(kv.first, line_);
                origin_->lines[child.path_] = child.line_;
                out.emplace_back(key, child);
            }
            return out;
        }

        std::vector<YamlValue> YamlValue::items() const
        {
            if (!node_.IsSequence())
                fail("expected a list, got " + kindOf(node_));
            std::vector<YamlValue> out;
            std::size_t i = 0;
            for (const auto &item : node_)
            {
                YamlValue child(item, path_ + "[" + std::to_string(i++) + "]", origin_);
                if (lineOf(item, 0) == 0)
                    child.line_ = line_;
                out.push_back(child);
            }
            return out;
        }

        double YamlValue::number() const
        {
            if (!node_.IsScalar())
                fail("expected a number, got " + kindOf(node_));
            const std::string &s = node_.Scalar();
            if (std::regex_match(s, nonFinitePattern()))
                fail("must be a finite number, got '" + s + "'");
            if (!std::regex_match(s, floatPattern()))
                fail("expected a number, got '" + s + "'");
            const double value = std::strtod(s.c_str(), nullptr);
            if (!std::isfinite(value))
                fail("must be a finite number, got '" + s + "'");
            return value;
        }

        double YamlValue::positive() const
        {
            const double value = number();
            if (!(value > 0.0))
                fail("must be positive, got " + node_.Scalar());
            return value;
        }

        double YamlValue::nonNegative() const
        {
            const double value = number();
            if (value < 0.0)
                fail("must not be negative, got " + node_.Scalar());
            return value;
        }

        unsigned long long YamlValue::count() const
        {
            if (!node_.IsScalar())
                fail("expected a non-negative integer, got " + kindOf(node_));
            const std::string &s = node_.Scalar();
            if (!std::regex_match(s, integerPattern()))
                fail("expected a non-negative integer, got '" + s + "'");
            if (s[0] == '-')
                fail("must not be negative, got " + s);
            try
            {
                return std::stoull(s);
            }
            catch (const std::exception &)
            {
                fail("integer out of range: " + s);
            }
        }

        bool YamlValue::boolean() const
        {
            if (node_.IsScalar())
            {
                const std::string &s = node_.Scalar();
                if (s == "true" || s == "True" || s == "TRUE")
                    return true;
                if (s == "false" || s == "False" || s == "FALSE")
                    return false;
            }
            fail("expected true or false, got " + kindOf(node_));
        }

        std::string YamlValue::text() const
        {
            if (!node_.IsScalar())
                fail("expected text, got " + kindOf(node_));
            return node_.Scalar();
        }

        std::string YamlValue::oneOf(std::initializer_list<const char *> choices) const
        {
            const std::string value = text();
            for (const char *c : choices)
                if (value == c)
                    return value;
            fail("unknown value '" + value + "' (expected one of: " + join(choices) + ")");
        }

        std::vector<double> YamlValue::numbers(std::size_t size) const
        {
            if (!node_.IsSequence())
                fail("expected a list of " + (size > 0 ? std::to_string(size) + " " : std::string()) + "numbers, got " +
                     kindOf(node_));
            std::vector<double> out;
            for (const auto &item : items())
                out.push_back(item.number());
            if (size > 0 && out.size() != size)
                fail("expected " + std::to_string(size) + " numbers, got " + std::to_string(out.size()));
            return out;
        }

        std::pair<double, double> YamlValue::range() const
        {
            if (node_.IsSequence() && node_.size() == 0)
                fail("empty range (expected [lo, hi])");
            const auto v = numbers(2);
            if (v[0] > v[1])
                fail("inverted range [" + node_[0].Scalar() + ", " + node_[1].Scalar() + "] (expected lo <= hi)");
            return {v[0], v[1]};
        }

        std::vector<double> YamlValue::flatNumbers() const
        {
            if (!node_.IsSequence())
                return {number()};
            std::vector<double> out;
            for (const auto &item : items())
            {
                const auto inner = item.flatNumbers();
                out.insert(out.end(), inner.begin(), inner.end());
            }
            return out;
        }

        std::string yamlToJson(const YAML::Node &node)
        {
            return toJson(node).dump();
        }
    }  // namespace glider
}  // namespace ompl
