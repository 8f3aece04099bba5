// `shrt inspect --skins` output: each skin's joints, their inverse bind matrices
// decomposed as nodes' transforms are, and their bind pose errors, as a text table, one
// JSON document, JSON lines (a joint a line) or CSV (a joint a row).
#pragma once

#include <optional>
#include <string>

#include "ops/inspect_skins.hpp"
#include "report/inspect_output.hpp"

namespace shrt {

struct InspectedSkins {
    std::string file;
    std::string format;             // "gltf", "glb"; empty when not known
    std::optional<SkinRead> skins;  // none when the file cannot be read
    std::string error;              // why not
};

// begin(), add() for each file in order, finish(); the settings' world is not read.
class SkinReport {
public:
    SkinReport(const InspectOutput& settings, OutputBuffer& out);
    void begin();  // json: the opening of the document; csv: the header
    // text: a summary line and the table (nothing for an unreadable file); json: an entry
    // of "files"; jsonl: a line a joint, or one with the error; csv: a row a joint.
    void add(const InspectedSkins& file);
    void finish();  // json: the closing of the document

private:
    void add_text(const InspectedSkins& file);
    void add_json(const InspectedSkins& file);
    void add_jsonl(const InspectedSkins& file);
    void add_csv(const InspectedSkins& file);

    const InspectOutput& settings_;
    OutputBuffer& out_;
    JsonWriter document_;
    bool first_text_ = true;
};

}  // namespace shrt
