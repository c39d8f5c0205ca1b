// One YAML reader for the project's files: malformed YAML, non-scalar and duplicated keys refused.
#include "hire/sim/YamlDocument.h"

#include <set>

#include "hire/core/Types.h"

namespace hire::sim
{
    namespace
    {
        std::string lineOf(const YAML::Node &n)
        {
            return " (line " + std::to_string(n.Mark().line + 1) + ")";
        }

        /// Walks every mapping below node; path is node's key path ("" at the root).
        void checkKeys(const YAML::Node &node, const std::string &path, const std::string &where)
        {
            if (node.IsSequence())
                for (std::size_t i = 0; i < node.size(); ++i)
                    checkKeys(node[i], path + "[" + std::to_string(i) + "]", where);
            if (!node.IsMap())
                return;
            std::set<std::string> seen;
            for (const auto &kv : node)
            {
                if (!kv.first.IsScalar())
                    throw InvalidInput(where + ": a key of " +
                                       (path.empty() ? "the document" : path) +
                                       " is not a plain name" + lineOf(kv.first));
                const std::string key =
                    path.empty() ? kv.first.Scalar() : path + "." + kv.first.Scalar();
                if (!seen.insert(kv.first.Scalar()).second)
                    throw InvalidInput(where + ": duplicate key " + key + lineOf(kv.first) +
                                       ": give each key once");
                checkKeys(kv.second, key, where);
            }
        }
    }  // namespace

    YAML::Node loadYamlDocument(const std::string &text, const std::string &where)
    {
        YAML::Node root;
        try
        {
            root = YAML::Load(text);
        }
        catch (const YAML::Exception &e)
        {
            throw InvalidInput(where + ": malformed YAML: " + e.what());
        }
        checkKeys(root, "", where);
        return root;
    }
}  // namespace hire::sim
