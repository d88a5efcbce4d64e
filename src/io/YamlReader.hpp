// Internal to the io layer (not installed): typed, located access to a YAML document, so that every problem becomes
// one line "FILE:LINE: key 'path.to.key': problem".
#ifndef OMPL_GLIDER_IO_YAML_READER_
#define OMPL_GLIDER_IO_YAML_READER_

#include <yaml-cpp/yaml.h>
#include <initializer_list>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ompl
{
    namespace glider
    {
        /** \brief Where a document came from, and the line of every key read so far (for later messages). */
        struct YamlOrigin
        {
            /** \brief The file name (or another name for in-memory text) used in messages. */
            std::string name;
            /** \brief Key path -> 1-based line, filled as keys are visited. */
            std::map<std::string, int> lines;
        };

        /** \brief A YAML node with its key path ("start.x", "environment.islands[1]") and origin. Every accessor
            throws InputError naming the file, line and key. */
        class YamlValue
        {
        public:
            /** \brief Wrap \a node found at \a path. */
            YamlValue(YAML::Node node, std::string path, std::shared_ptr<YamlOrigin> origin);

            /** \brief Parse a document whose root must be a mapping; an empty document, a syntax error or another
                root is an InputError. */
            static YamlValue parseDocument(const std::string &text, std::shared_ptr<YamlOrigin> origin);

            /** \brief The key path ("" for the root). */
            const std::string &path() const { return path_; }
            /** \brief 1-based line of the node. */
            int line() const { return line_; }
            /** \brief The underlying node. */
            const YAML::Node &node() const { return node_; }

            /** \brief "FILE:LINE: key 'path': " (or "FILE:LINE: " at the root). */
            std::string where() const;
            /** \brief Throw InputError(where() + problem). */
            [[noreturn]] void fail(const std::string &problem) const;

            /** \brief True for a mapping. */
            bool isMap() const { return node_.IsMap(); }
            /** \brief True for a sequence. */
            bool isSequence() const { return node_.IsSequence(); }

            /** \brief Fail unless every key of this mapping is in \a allowed (suggesting the closest one). Also
                rejects duplicate keys. */
            void allowOnly(std::initializer_list<const char *> allowed) const;
            /** \brief The child at \a key, or nothing if absent or null. Fails if this is not a mapping. */
            std::optional<YamlValue> get(const std::string &key) const;
            /** \brief The child at \a key; fails here ("missing") if absent or null. */
            YamlValue require(const std::string &key) const;
            /** \brief A stand-in for \a key at this node's line, to report a key that is absent. */
            YamlValue at(const std::string &key) const;
            /** \brief True if \a key is present with a non-null value. */
            bool has(const std::string &key) const { return get(key).has_value(); }

            /** \brief The entries of a mapping in document order. */
            std::vector<std::pair<std::string, YamlValue>> entries() const;
            /** \brief The items of a sequence. */
            std::vector<YamlValue> items() const;

            /** \brief A finite number. */
            double number() const;
            /** \brief A number > 0. */
            double positive() const;
            /** \brief A number >= 0. */
            double nonNegative() const;
            /** \brief A non-negative integer. */
            unsigned long long count() const;
            /** \brief true/false. */
            bool boolean() const;
            /** \brief A scalar as text. */
            std::string text() const;
            /** \brief A scalar among \a choices. */
            std::string oneOf(std::initializer_list<const char *> choices) const;
            /** \brief A list of finite numbers; of exactly \a size elements when size > 0. */
            std::vector<double> numbers(std::size_t size = 0) const;
            /** \brief A list [lo, hi] with lo <= hi. */
            std::pair<double, double> range() const;
            /** \brief A list of numbers, nested lists flattened in order. */
            std::vector<double> flatNumbers() const;

        private:
            YAML::Node node_;
            std::string path_;
            int line_;
            std::shared_ptr<YamlOrigin> origin_;
        };

        /** \brief The document as JSON text (scalars typed as YAML 1.2 core would: null, bool, int, float, string). */
        std::string yamlToJson(const YAML::Node &node);
    }  // namespace glider
}  // namespace ompl

#endif
