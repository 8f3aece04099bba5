// `shrt inspect --animations` output: a channel a row, or with --keys every key, as text,
// a JSON document, JSON lines or CSV, written channel after channel into an OutputBuffer
// (a channel's keys are made, written and freed before the next channel's).
#pragma once

#include <string>
#include <vector>

#include "ops/inspect_animations.hpp"
#include "report/inspect_output.hpp"

namespace shrt {

struct AnimationOutput {
    Convention convention;
    bool keys = false;  // every key, not only a line a channel
    int digits = 6;     // text only
    InspectFormat format = InspectFormat::text;
};

// begin(); for each file begin_file(), add() for each channel whose keys were read, and
// end_file(), or unreadable(); finish().
class AnimationReport {
public:
    AnimationReport(const AnimationOutput& settings, OutputBuffer& out);
    void begin();
    void begin_file(const std::string& file, std::string_view format, const AnimationInspection& inspection);
    void add(const AnimationInspection& inspection, size_t channel, const ChannelKeys& keys);
    void end_file();
    void unreadable(const std::string& file, std::string_view format, const std::string& error);
    void finish();

private:
    void text_channel(const AnimationInspection& inspection, const AnimationChannel& c, const ChannelKeys& keys);
    void json_channel(JsonWriter& w, const AnimationInspection& inspection, const AnimationChannel& c,
                      const ChannelKeys& keys);
    void csv_channel(const AnimationInspection& inspection, const AnimationChannel& c, const ChannelKeys& keys);
    JsonWriter line_start();  // jsonl: a line's object, open after its file, format and convention
    void write_key(JsonWriter& w, const AnimationChannel& c, const ChannelKeys& keys, size_t k);

    const AnimationOutput& settings_;
    OutputBuffer& out_;
    JsonWriter document_;      // --format json: open across files
    std::string file_, format_;
    std::string line_prefix_;  // jsonl: "file", "format" and "convention" members; csv: the file field
    Table channels_;           // text without --keys: the file's channels
    bool first_file_ = true;
};

}  // namespace shrt
