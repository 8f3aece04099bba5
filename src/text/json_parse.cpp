#include "text/json_parse.hpp"

#include <charconv>
#include <cstdint>
#include <deque>
#include <utility>

#include "text/json_string.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

class Parser {
public:
    explicit Parser(std::string_view text) : p_(text.data()), end_(text.data() + text.size()) {}

    bool document(json& out) {
        space();
        if (!value(out, 0)) return false;
        space();
        return p_ == end_;
    }

private:
    void space() {
        while (p_ != end_ && (*p_ == ' ' || *p_ == '\n' || *p_ == '\r' || *p_ == '\t')) ++p_;
    }

    bool literal(std::string_view word) {
        if (static_cast<size_t>(end_ - p_) < word.size() || std::string_view(p_, word.size()) != word) return false;
        p_ += word.size();
        return true;
    }

    bool value(json& out, int depth) {
        // `depth` containers enclose this value; one more would be too deep.
        if (p_ == end_ || ((*p_ == '{' || *p_ == '[') && depth >= kQuickParseMaxDepth)) return false;
        switch (*p_) {
            case '{': return object(out, depth);
            case '[': return array(out, depth);
            case '"': {
                std::string s;
                if (!string(s)) return false;
                out = std::move(s);
                return true;
            }
            case 't': return literal("true") && (out = true, true);
            case 'f': return literal("false") && (out = false, true);
            case 'n': return literal("null") && (out = nullptr, true);
            default: return number(out);
        }
    }

    // At `close` (consumed): true with `done` set. Used after an opening bracket, where
    // the container may be empty, and after each element, where a comma must follow else.
    bool closes(char close, bool& done) {
        space();
        done = p_ != end_ && *p_ == close;
        if (done) ++p_;
        return done;
    }
    bool next(char close, bool& done) {
        if (closes(close, done)) return true;
        if (p_ == end_ || *p_ != ',') return false;
        ++p_;
        space();
        return true;
    }

    // An object's members are gathered first, then moved into it at once: growing its
    // member vector one member at a time copied every key at each reallocation (the key
    // is const there), nearly half the parse of a document of 100,000 small nodes. The
    // gathering vector of each depth is kept, so it costs no allocation after the first.
    bool object(json& out, int depth) {
        ++p_;  // '{'
        out = json::object();
        if (pending_.size() <= static_cast<size_t>(depth)) pending_.resize(static_cast<size_t>(depth) + 1);
        std::vector<std::pair<std::string, json>>& pending = pending_[static_cast<size_t>(depth)];
        pending.clear();
        bool done = false;
        if (closes('}', done)) return true;
        while (!done) {
            std::string key;
            if (p_ == end_ || *p_ != '"' || !string(key)) return false;
            space();
            if (p_ == end_ || *p_ != ':') return false;
            ++p_;
            space();
            json item;
            if (!value(item, depth + 1)) return false;
            // nlohmann keeps the first place and the last value of a repeated key.
            for (const auto& member : pending)
                if (member.first == key) return false;
            pending.emplace_back(std::move(key), std::move(item));
            if (!next('}', done)) return false;
        }
        auto& members = out.get_ref<json::object_t&>();
        members.reserve(pending.size());
        for (auto& [key, item] : pending) members.emplace_back(std::move(key), std::move(item));
        return true;
    }

    bool array(json& out, int depth) {
        ++p_;  // '['
        out = json::array();
        auto& items = out.get_ref<json::array_t&>();
        bool done = false;
        if (closes(']', done)) return true;
        while (!done) {
            items.emplace_back();
            if (!value(items.back(), depth + 1)) return false;
            if (!next(']', done)) return false;
        }
        return true;
    }

    bool string(std::string& out) {
        ++p_;  // '"'
        const char* run = p_;
        while (p_ != end_) {
            const auto c = static_cast<unsigned char>(*p_);
            if (c == '"') {
                out.append(run, p_);
                ++p_;
                return true;
            }
            if (c < 0x20) return false;
            if (c == '\\') {
                out.append(run, p_);
                ++p_;
                if (!append_json_escape(p_, end_, out)) return false;
                run = p_;
            } else if (c < 0x80) {
                ++p_;
            } else {
                const size_t n = utf8_sequence_length(p_, end_);
                if (n == 0) return false;
                p_ += n;
            }
        }
        return false;
    }

    static bool digit(char c) { return c >= '0' && c <= '9'; }

    // RFC 8259 numbers: integers as nlohmann types them (unsigned when not negative, else
    // signed), others as doubles, all correctly rounded by from_chars as strtod rounds.
    bool number(json& out) {
        const char* start = p_;
        const bool negative = *p_ == '-';
        if (negative) ++p_;
        if (p_ == end_ || !digit(*p_)) return false;
        if (*p_ == '0')
            ++p_;
        else
            while (p_ != end_ && digit(*p_)) ++p_;
        bool integer = true;
        if (p_ != end_ && *p_ == '.') {
            integer = false;
            ++p_;
            if (p_ == end_ || !digit(*p_)) return false;
            while (p_ != end_ && digit(*p_)) ++p_;
        }
        if (p_ != end_ && (*p_ == 'e' || *p_ == 'E')) {
            integer = false;
            ++p_;
            if (p_ != end_ && (*p_ == '+' || *p_ == '-')) ++p_;
            if (p_ == end_ || !digit(*p_)) return false;
            while (p_ != end_ && digit(*p_)) ++p_;
        }
        if (integer) {
            if (negative) {
                int64_t v = 0;
                auto [at, ec] = std::from_chars(start, p_, v);
                if (ec != std::errc() || at != p_) return false;  // out of range: nlohmann makes it a double
                out = v;
            } else {
                uint64_t v = 0;
                auto [at, ec] = std::from_chars(start, p_, v);
                if (ec != std::errc() || at != p_) return false;
                out = v;
            }
            return true;
        }
        double v = 0;
        auto [at, ec] = std::from_chars(start, p_, v);
        if (ec != std::errc() || at != p_) return false;  // out of double range: as strtod says
        out = v;
        return true;
    }

    const char* p_;
    const char* end_;
    // Members being gathered, one list per depth; a deque, so that a deeper object adding
    // its list leaves the shallower ones where they are.
    std::deque<std::vector<std::pair<std::string, json>>> pending_;
};

}  // namespace

std::optional<json> parse_json_quickly(std::string_view text) {
    json out;
    Parser parser(text);
    if (!parser.document(out)) return std::nullopt;
    return out;
}

}  // namespace shrt
