#include "text/depfile.hpp"

namespace shrt {

bool escape_make_path(const std::string& path, std::string& out) {
    for (size_t i = 0; i < path.size(); ++i) {
        const char c = path[i];
        if (c == '\n' || c == '\r') return false;
        if (c == ' ' || c == '#') {
            // Backslashes just before are literal only if doubled.
            for (size_t k = i; k > 0 && path[k - 1] == '\\'; --k) out += '\\';
            out += '\\';
            out += c;
        } else if (c == '$') {
            out += "$$";
        } else {
            out += c;
        }
    }
    return true;
}

bool make_depfile(const std::vector<DepRule>& rules, std::string& text, std::string& error) {
    for (const DepRule& rule : rules) {
        if (!escape_make_path(rule.output, text)) {
            error = "'" + rule.output + "' cannot be named in a depfile";
            return false;
        }
        text += ':';
        for (const std::string& input : rule.inputs) {
            text += ' ';
            if (!escape_make_path(input, text)) {
                error = "'" + input + "' cannot be named in a depfile";
                return false;
            }
        }
        text += '\n';
    }
    return true;
}

}  // namespace shrt
