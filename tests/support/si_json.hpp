#pragma once
// The JSON hawser writes is SI: no key names a degree or a kilo-unit.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hawser::test {

/// The paths of the keys of `j` (at any depth) that end in "_deg" or hold "kN".
inline std::vector<std::string> non_si_keys(const nlohmann::json& j, const std::string& at = "") {
    std::vector<std::string> found;
    if (j.is_object()) {
        for (const auto& [key, value] : j.items()) {
            const bool degrees = key.size() >= 4 && key.compare(key.size() - 4, 4, "_deg") == 0;
            if (degrees || key.find("kN") != std::string::npos) found.push_back(at + "/" + key);
            for (auto& k : non_si_keys(value, at + "/" + key))
                found.push_back(std::move(k));
        }
    } else if (j.is_array()) {
        for (const auto& value : j)
            for (auto& k : non_si_keys(value, at + "[]"))
                found.push_back(std::move(k));
    }
    return found;
}

} // namespace hawser::test
