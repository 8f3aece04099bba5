// What an accessor holds for a primitive, which decides how a bake transforms it.
#pragma once

#include <string>

namespace shrt::bake {

// `copy`: its values as they are, for the data of a Draco primitive that becomes plain
// accessors.
enum class Role { position, normal, tangent, position_delta, normal_delta, tangent_delta, copy };

inline const char* role_name(Role role) {
    switch (role) {
        case Role::position: return "POSITION";
        case Role::normal: return "NORMAL";
        case Role::tangent: return "TANGENT";
        case Role::position_delta: return "target POSITION";
        case Role::normal_delta: return "target NORMAL";
        case Role::tangent_delta: return "target TANGENT";
        case Role::copy: return "attribute";
    }
    return "";
}

inline int expected_components(Role role) { return role == Role::tangent ? 4 : 3; }

inline bool role_of(const std::string& semantic, bool target, Role& role) {
    if (semantic == "POSITION") role = target ? Role::position_delta : Role::position;
    else if (semantic == "NORMAL") role = target ? Role::normal_delta : Role::normal;
    else if (semantic == "TANGENT") role = target ? Role::tangent_delta : Role::tangent;
    else return false;
    return true;
}

}  // namespace shrt::bake
