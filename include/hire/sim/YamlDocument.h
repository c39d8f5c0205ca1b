#ifndef HIRE_SIM_YAML_DOCUMENT_H
#define HIRE_SIM_YAML_DOCUMENT_H

#include <yaml-cpp/yaml.h>
#include <string>

namespace hire::sim
{
    /**
     * Parses text as one YAML document and refuses what yaml-cpp lets through: a mapping key
     * that is not a scalar (`[1]: 2`), and a key given twice in one mapping (yaml-cpp keeps both
     * pairs: a lookup finds the first, a loop over the pairs applies the last, so one of the two
     * values is silently dropped). Throws InvalidInput naming where, the key path and its line,
     * or yaml-cpp's message for malformed YAML. The project's YAML files (run configurations,
     * YAML worlds) are read through it.
     */
    YAML::Node loadYamlDocument(const std::string &text, const std::string &where);
}  // namespace hire::sim

#endif
