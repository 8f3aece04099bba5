// JSON written straight into a string as it is produced, in the layout of dump_json: a
// report of 100,000 nodes needs no document tree built, copied and freed first.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace shrt {

// Appends a JSON string literal: plain text copied, the rest escaped as nlohmann does.
void append_json_string(std::string& out, std::string_view text);

class JsonWriter {
public:
    // indent < 0: one line, no spaces. Otherwise the layout of dump_json(value, indent).
    explicit JsonWriter(std::string& out, int indent = -1);
    // A writer for items of an array (not flat) that another writer has open at depth
    // `depth` (its depth() there), `written` items already in it: what it writes continues
    // that array exactly. The other writer is told with add_items() before it goes on.
    JsonWriter(std::string& out, int indent, size_t depth, size_t written);
    size_t depth() const { return stack_.size(); }
    void add_items(size_t count) { stack_.back().count += count; }

    // Inside an object, before its value.
    JsonWriter& key(std::string_view name);

    void value(double number);  // shortest round-trip form; -0 as 0; non-finite as null
    void value(int64_t number);
    void value(int number) { value(static_cast<int64_t>(number)); }
    void value(size_t number) { value(static_cast<int64_t>(number)); }
    void value(std::string_view text);
    void value(const char* text) { value(std::string_view(text)); }
    void null();
    // A value already written as JSON text in this writer's layout (a one-line writer's,
    // or a scalar), copied as it is.
    void raw(std::string_view json_text);
    // Inside an object: `count` members already written as JSON text in this writer's
    // layout ("\"a\":1,\"b\":2" for a one-line writer), copied as they are.
    void members(std::string_view json_text, size_t count);

    void begin_object();
    void end_object();
    // A flat array stays on one line ("[1, 2, 3]"); give it scalars only, as dump_json
    // keeps exactly the arrays without containers flat.
    void begin_array(bool flat);
    void end_array();

    std::string& out() { return out_; }

private:
    struct Level {
        bool object;
        bool flat;
        size_t count;
    };
    void separator(bool comma, size_t depth);
    void before_value();
    void newline(size_t depth);
    void close(char bracket);

    std::string& out_;
    int indent_;
    std::string breaks_;
    std::vector<Level> stack_;
};

}  // namespace shrt
