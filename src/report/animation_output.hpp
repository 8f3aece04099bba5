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
// end_file(), or unreadable(); finish(). A channel's text can also be made on another
// thread, channel_text() (when made_apart()), and handed to add_text() in channel order.
class AnimationReport {
public:
    AnimationReport(const AnimationOutput& settings, OutputBuffer& out);
    void begin();
    void begin_file(const std::string& file, std::string_view format, const AnimationInspection& inspection);
    void add(const AnimationInspection& inspection, size_t channel, const ChannelKeys& keys);
    void end_file();
    void unreadable(const std::string& file, std::string_view format, const std::string& error);
    void finish();

    // Whether a channel is text of its own: all but text without --keys, whose channels
    // are rows of one table.
    bool made_apart() const { return settings_.keys || settings_.format != InspectFormat::text; }
    void channel_text(const AnimationInspection& inspection, size_t channel, const ChannelKeys& keys,
                      std::string& text) const;
    void add_text(std::string_view text);

private:
    void table_row(const AnimationInspection& inspection, const AnimationChannel& c, const ChannelKeys& keys);
    void keys_text(const AnimationInspection& inspection, const AnimationChannel& c, const ChannelKeys& keys,
                   std::string& out) const;
    void json_channel(JsonWriter& w, bool whole, const AnimationInspection& inspection, const AnimationChannel& c,
                      const ChannelKeys& keys) const;
    void csv_channel(const AnimationInspection& inspection, const AnimationChannel& c, const ChannelKeys& keys,
                     std::string& line) const;
    void write_key(JsonWriter& w, const AnimationChannel& c, const ChannelKeys& keys, size_t k) const;

    const AnimationOutput& settings_;
    OutputBuffer& out_;
    JsonWriter document_;      // --format json: open across files
    size_t channels_depth_ = 0;  // json: the depth of the file's channels array
    size_t written_ = 0;         // channels of the file written
    // jsonl: the members "file", "format" and "convention" every line begins with; csv:
    // the file field
    std::string line_prefix_;
    Table channels_;  // text without --keys: the file's channels
    bool first_file_ = true;
};

}  // namespace shrt
