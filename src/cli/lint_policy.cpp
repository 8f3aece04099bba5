#include "cli/lint_policy.hpp"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "io/byte_source.hpp"
#include "math/euler.hpp"

namespace shrt {
namespace {

using json = nlohmann::json;

bool set_enabled(ResolvedLintPolicy& r, const std::string& id, bool on, std::string& error) {
    int i = check_index(id);
    if (i < 0) {
        error = "unknown check '" + id + "'";
        return false;
    }
    r.policy.enabled[i] = on;
    return true;
}

bool set_severity(ResolvedLintPolicy& r, const std::string& id, const std::string& level, std::string& error) {
    int i = check_index(id);
    std::optional<Severity> s = parse_severity(level);
    if (i < 0 || !s) {
        error = i < 0 ? "unknown check '" + id + "'" : "unknown severity '" + level + "' (error, warning, info)";
        return false;
    }
    r.policy.severity[i] = *s;
    r.policy.severity_set[i] = true;
    return true;
}

bool set_fail_on(ResolvedLintPolicy& r, const std::string& level, std::string& error) {
    if (level == "never") {
        r.fail_on = std::nullopt;
        return true;
    }
    r.fail_on = parse_severity(level);
    if (!r.fail_on) error = "fail-on '" + level + "' is not error, warning, info or never";
    return r.fail_on.has_value();
}

bool set_order(ResolvedLintPolicy& r, const std::string& name, std::string& error) {
    std::optional<Sequence> seq = parse_sequence(name);
    if (!seq) error = "'" + name + "' is not a sequence";
    if (seq) r.policy.order = *seq;
    return seq.has_value();
}

bool apply_config(const std::string& path, ResolvedLintPolicy& r, std::string& error) {
    std::string reason, text;
    std::shared_ptr<ByteSource> file = open_file_source(path, reason);
    if (!file || !file->read(0, file->size(), text, reason)) {
        error = path + ": " + reason;
        return false;
    }
    json config = json::parse(text, nullptr, false);
    if (config.is_discarded() || !config.is_object()) {
        error = path + ": not a JSON object";
        return false;
    }
    auto strings = [&](const json& v, const char* key, std::vector<std::string>& out) {
        if (!v.is_array() || !std::all_of(v.begin(), v.end(), [](const json& x) { return x.is_string(); })) {
            error = path + ": " + key + " must be an array of check ids";
            return false;
        }
        for (const json& x : v) out.push_back(x.get<std::string>());
        return true;
    };
    for (auto it = config.begin(); it != config.end(); ++it) {
        const std::string& key = it.key();
        const json& v = it.value();
        std::vector<std::string> ids;
        bool ok = true;
        if (key == "fail_on" && v.is_string()) {
            ok = set_fail_on(r, v.get<std::string>(), error);
        } else if (key == "enable" || key == "disable") {
            ok = strings(v, key.c_str(), ids);
            for (const std::string& id : ids) ok = ok && set_enabled(r, id, key == "enable", error);
        } else if (key == "severity" && v.is_object()) {
            for (auto s = v.begin(); ok && s != v.end(); ++s)
                ok = s.value().is_string() && set_severity(r, s.key(), s.value().get<std::string>(), error);
            if (!ok && error.empty()) error = "severity levels must be strings";
        } else if (key == "shear_tolerance" && v.is_number() && v.get<double>() >= 0) {
            r.policy.shear_tolerance = v.get<double>();
        } else if (key == "order" && v.is_string()) {
            ok = set_order(r, v.get<std::string>(), error);
        } else {
            error = "unknown setting or bad value for '" + key +
                    "' (settings: fail_on, enable, disable, severity, shear_tolerance, order)";
            ok = false;
        }
        if (!ok) {
            if (error.rfind(path, 0) != 0) error = path + ": " + error;
            return false;
        }
    }
    return true;
}

}  // namespace

std::optional<ResolvedLintPolicy> resolve_lint_policy(const LintPolicyArgs& args, std::string& error) {
    ResolvedLintPolicy r;
    if (!args.config.empty() && !apply_config(args.config, r, error)) return std::nullopt;
    for (const std::string& id : args.enable)
        if (!set_enabled(r, id, true, error)) return std::nullopt;
    for (const std::string& id : args.disable)
        if (!set_enabled(r, id, false, error)) return std::nullopt;
    for (const std::string& pair : args.severity) {
        size_t eq = pair.find('=');
        if (eq == std::string::npos) {
            error = "--severity '" + pair + "' is not ID=LEVEL";
            return std::nullopt;
        }
        if (!set_severity(r, pair.substr(0, eq), pair.substr(eq + 1), error)) return std::nullopt;
    }
    if (!args.fail_on.empty() && !set_fail_on(r, args.fail_on, error)) return std::nullopt;
    if (args.shear_tolerance) r.policy.shear_tolerance = *args.shear_tolerance;
    if (!args.order.empty() && !set_order(r, args.order, error)) return std::nullopt;
    return r;
}

}  // namespace shrt
