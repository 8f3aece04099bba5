#include "report/lint_output.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

std::string located(const Finding& f) { return f.location.empty() ? f.message : f.location + ": " + f.message; }

// GitHub annotation properties and messages escape %, CR, LF (and , : in properties).
std::string escape_github(const std::string& s, bool property) {
    std::string out;
    for (char c : s) {
        if (c == '%') out += "%25";
        else if (c == '\r') out += "%0D";
        else if (c == '\n') out += "%0A";
        else if (property && c == ':') out += "%3A";
        else if (property && c == ',') out += "%2C";
        else out += c;
    }
    return out;
}

std::string_view sarif_level(Severity s) {
    return s == Severity::error ? "error" : s == Severity::warning ? "warning" : "note";
}

}  // namespace

LintSummary summarize(const std::vector<LintedFile>& files) {
    LintSummary s;
    s.files = files.size();
    for (const LintedFile& f : files) {
        if (!f.unreadable.empty()) ++s.unreadable;
        for (const Finding& x : f.findings)
            ++(x.severity == Severity::error ? s.errors : x.severity == Severity::warning ? s.warnings : s.infos);
    }
    return s;
}

std::string lint_text(const LintedFile& file) {
    // Measured, then appended piece by piece: a node-heavy file has 100,000 findings and
    // more, and a string that grows as it goes copies them again and again.
    size_t size = 0;
    for (const Finding& f : file.findings)
        size += file.file.size() + f.location.size() + f.id.size() + f.message.size() + f.fix.size() + 32;
    std::string out;
    out.reserve(size);
    for (const Finding& f : file.findings) {
        out.append(file.file).append(": ");
        if (!f.location.empty()) out.append(f.location).append(": ");
        out.append(severity_name(f.severity)).append(" ").append(f.id).append(": ").append(f.message);
        if (!f.fix.empty()) out.append(" (fix: ").append(f.fix).append(")");
        out += '\n';
    }
    return out;
}

std::string lint_text_summary(const LintSummary& s) {
    auto plural = [](size_t n, const char* word) { return std::to_string(n) + " " + word + (n == 1 ? "" : "s"); };
    const std::string unreadable = s.unreadable ? " (" + std::to_string(s.unreadable) + " unreadable)" : "";
    return plural(s.files, "file") + unreadable + ": " + plural(s.errors, "error") + ", " + plural(s.warnings, "warning") + ", " +
           std::to_string(s.infos) + " info\n";
}

std::string lint_github(const LintedFile& file) {
    std::string out;
    for (const Finding& f : file.findings) {
        const char* command = f.severity == Severity::error ? "error" : f.severity == Severity::warning ? "warning" : "notice";
        std::string message = located(f) + (f.fix.empty() ? "" : " (fix: " + f.fix + ")");
        out += std::string("::") + command + " file=" + escape_github(file.file, true) + ",title=" + escape_github(f.id, true) +
               "::" + escape_github(message, false) + "\n";
    }
    return out;
}

json lint_json(const std::vector<LintedFile>& files) {
    json doc;
    doc["shrt"] = SHRT_VERSION;
    json list = json::array();
    for (const LintedFile& f : files) {
        json findings = json::array();
        for (const Finding& x : f.findings) {
            json j = {{"id", x.id}, {"severity", severity_name(x.severity)}, {"location", x.location}};
            if (!x.pointer.empty()) j["pointer"] = x.pointer;
            j["message"] = x.message;
            if (!x.fix.empty()) j["fix"] = x.fix;
            findings.push_back(std::move(j));
        }
        json entry = {{"file", f.file}};
        if (!f.unreadable.empty()) entry["unreadable"] = f.unreadable;
        entry["findings"] = std::move(findings);
        list.push_back(std::move(entry));
    }
    doc["files"] = std::move(list);
    LintSummary s = summarize(files);
    doc["summary"] = {{"files", s.files}, {"unreadable", s.unreadable}, {"error", s.errors}, {"warning", s.warnings}, {"info", s.infos}};
    return doc;
}

json lint_sarif(const std::vector<LintedFile>& files) {
    json rules = json::array();
    auto rule = [](std::string_view id, std::string_view text, Severity s) {
        return json{{"id", id},
                    {"shortDescription", {{"text", text}}},
                    {"defaultConfiguration", {{"level", sarif_level(s)}}}};
    };
    for (const CheckInfo& c : all_checks()) rules.push_back(rule(c.id, c.summary, c.severity));

    json results = json::array();
    for (const LintedFile& f : files)
        for (const Finding& x : f.findings) {
            json location = {{"physicalLocation", {{"artifactLocation", {{"uri", f.file}}}}}};
            if (!x.location.empty()) location["logicalLocations"] = json::array({{{"fullyQualifiedName", x.location}}});
            if (!x.pointer.empty()) location["properties"] = {{"jsonPointer", x.pointer}};
            json result = {{"ruleId", x.id},
                           {"level", sarif_level(x.severity)},
                           {"message", {{"text", x.message + (x.fix.empty() ? "" : " (fix: " + x.fix + ")")}}},
                           {"locations", json::array({location})}};
            results.push_back(std::move(result));
        }
    // A file that could not be read is a failure of the run, not a result (SARIF §3.20.21).
    json notifications = json::array();
    for (const LintedFile& f : files)
        if (!f.unreadable.empty())
            notifications.push_back(
                {{"level", "error"},
                 {"message", {{"text", f.unreadable}}},
                 {"locations", json::array({{{"physicalLocation", {{"artifactLocation", {{"uri", f.file}}}}}}})}});
    json invocation = {{"executionSuccessful", notifications.empty()}};
    if (!notifications.empty()) invocation["toolExecutionNotifications"] = std::move(notifications);
    json driver = {{"name", "shrt"}, {"version", SHRT_VERSION}, {"rules", std::move(rules)}};
    return {{"$schema", "https://json.schemastore.org/sarif-2.1.0.json"},
            {"version", "2.1.0"},
            {"runs", json::array({{{"tool", {{"driver", std::move(driver)}}},
                                   {"invocations", json::array({std::move(invocation)})},
                                   {"results", std::move(results)}}})}};
}

}  // namespace shrt
