#include "gltf/scan_node_table.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cstring>
#include <memory>
#include <thread>

#include "io/memory_reserve.hpp"
#include "text/json_parse.hpp"
#include "text/json_string.hpp"

namespace shrt {
namespace {

constexpr int kMaxDepth = 512;

// RFC 8259 as nlohmann's parser reads it: any failure throws Defer, and the caller hands
// the text to that parser.
struct Defer {};

struct Aside;

class Scanner {
public:
    Scanner(std::string_view text, NodeSpans* spans, const ScanOptions& options = {})
        : begin_(text.data()), p_(text.data()), end_(text.data() + text.size()), spans_(spans), options_(options) {}

    // The second thread's part: the nodes array from `from`, an element's first byte, to
    // its end; `count` the nodes read. Fails (Defer) once `abandon` is set, checked at
    // every container's element, and past `max_nodes` or the room reserved for its
    // tables: a start that was inside a string of "{},{},..." would otherwise turn each 3
    // bytes into a 352-byte record until the first thread got past it.
    const char* rest_of_nodes(const char* from, NodeTable& table, const std::atomic<bool>& abandon, size_t max_nodes,
                              size_t& count) {
        p_ = from;
        released_ = from;
        abandon_ = &abandon;
        const size_t items = table.items.capacity();
        for (count = 0;;) {
            if (count == max_nodes || table.items.size() > items) throw Defer{};
            node(table);
            ++count;
            done_up_to(kReleaseEvery);
            space();
            if (peek() == ',') {
                ++p_;
                space();
                continue;
            }
            expect(']');
            return p_;
        }
    }

    ScannedNodes document() {
        ScannedNodes out;
        space();
        if (peek() != '{') throw Defer{};
        object(spans_ ? &spans_->top_level : nullptr, [&](std::string_view key) {
            if (key == "asset")
                out.asset = asset();
            else if (key == "nodes")
                nodes(out.table);
            else if (key == "scenes")
                scenes(out.table);
            else
                skip(1);
            done_up_to(0);
        });
        space();
        if (p_ != end_) throw Defer{};
        if (spans_) check_plain(spans_->top_level, 0);
        out.nodes_aside = nodes_aside_;
        return out;
    }

    // Where done_with has been told of the text up to.
    const char* released() const { return released_; }

    // Text [at] is one element of "nodes", read into `out` but for its children; with
    // `members`, its members' spans into it (offsets in the whole text), their keys checked
    // to be plain (spans_ then says).
    // `out` null: the members' values are only checked (their spans are what is wanted).
    void node_at(TextSpan at, NodeRecord* out, std::vector<MemberSpan>* members) {
        if (at.begin > at.end || at.end > static_cast<size_t>(end_ - begin_)) throw Defer{};
        p_ = begin_ + at.begin;
        end_ = begin_ + at.end;
        read_children_ = false;
        NodeTable unused;
        if (out) *out = NodeRecord{};
        if (members) members->clear();
        space();
        if (peek() != '{') {
            skip(2);
        } else {
            if (out) out->is_object = true;
            object(members, [&](std::string_view key) {
                if (out)
                    node_member(*out, key, unused);
                else
                    skip(3);
            });
            if (members) check_plain(*members, 0);
        }
        space();
        if (p_ != end_) throw Defer{};
    }

private:
    char peek() const { return p_ < end_ ? *p_ : '\0'; }

    // Tells done_with of the text read since it was last told, once it is `at_least` bytes.
    void done_up_to(size_t at_least) {
        if (!options_.done_with || static_cast<size_t>(p_ - released_) < at_least || p_ == released_) return;
        options_.done_with(offset(released_), offset(p_));
        released_ = p_;
    }
    static constexpr size_t kReleaseEvery = size_t{4} << 20;
    void check_abandon() const {
        if (abandon_ && abandon_->load(std::memory_order_relaxed)) throw Defer{};
    }
    void expect(char c) {
        if (peek() != c) throw Defer{};
        ++p_;
    }
    void space() {
        while (p_ < end_ && (*p_ == ' ' || *p_ == '\n' || *p_ == '\r' || *p_ == '\t')) ++p_;
    }

    // `{` key: value, ... `}`, with `member(key)` reading each value (white space before it
    // skipped). A repeated key is read again: the last one wins, as in nlohmann's tree.
    template <class Member>
    void object(Member&& member) {
        object(nullptr, member);
    }
    // The same, recording each member's key and span in `record` when given.
    template <class Member>
    void object(std::vector<MemberSpan>* record, Member&& member) {
        expect('{');
        space();
        if (peek() == '}') {
            ++p_;
            return;
        }
        for (;;) {
            check_abandon();
            space();
            const char* key_begin = p_;
            std::string_view key = string(key_);
            // A decoded key (it had escapes) lives in key_, which the value may reuse: such
            // a text is not edited in place, so the key is not recorded.
            const bool decoded = key.data() < begin_ || key.data() >= end_;
            if (record && decoded) spans_->plain = false;
            space();
            expect(':');
            space();
            const char* value_begin = p_;
            member(key);
            if (record && !decoded)
                record->push_back({key, {offset(key_begin), offset(p_)}, {offset(value_begin), offset(p_)}});
            space();
            if (peek() == ',') {
                ++p_;
                continue;
            }
            expect('}');
            return;
        }
    }

    // `[` value, ... `]`, with `element(i)` reading each.
    template <class Element>
    size_t array(Element&& element) {
        return array(element, [](size_t) { return false; });
    }
    // The same, asking `finished(i)` before element i whether the rest of the array, its
    // `]` included, has been read by other means.
    template <class Element, class Finished>
    size_t array(Element&& element, Finished&& finished) {
        expect('[');
        space();
        size_t count = 0;
        if (peek() == ']') {
            ++p_;
            return 0;
        }
        for (;;) {
            check_abandon();
            space();
            if (finished(count)) return count;
            element(count++);
            space();
            if (peek() == ',') {
                ++p_;
                continue;
            }
            expect(']');
            return count;
        }
    }

    AssetVersion asset() {
        AssetVersion a;
        if (peek() != '{') {
            skip(1);
            return a;
        }
        a.is_object = true;
        object([&](std::string_view key) {
            if (key != "version") return skip(2);
            if (peek() == '"')
                a.version = std::string(string(value_));
            else
                a.version.reset(), skip(2);
        });
        return a;
    }

    // An array into one T a element; a value that is not an array leaves `out` empty. For
    // each element that is an object, opened(t) and then member(t, key) for its members.
    template <class T, class Opened, class Member>
    void elements(std::vector<T>& out, Opened&& opened, Member&& member) {
        out.clear();
        if (peek() != '[') return skip(1);
        array([&](size_t) { element(out.emplace_back(), opened, member, false); });
    }
    // One element of such an array, into `t`. `record`: its span goes to spans_->nodes, and
    // its keys are checked to be plain.
    template <class T, class Opened, class Member>
    void element(T& t, Opened&& opened, Member&& member, bool record) {
        const char* start = p_;
        if (peek() != '{') {
            skip(2);
        } else {
            opened(t);
            if (record) checked_.clear();
            object(record ? &checked_ : nullptr, [&](std::string_view key) { member(t, key); });
            if (record) check_plain(checked_, 0);
        }
        if (record) spans_->nodes.push_back({offset(start), offset(p_)});
    }

    size_t offset(const char* at) const { return static_cast<size_t>(at - begin_); }

    // Clears `plain` when a key among record[from, end) repeats: pairwise for the few members
    // a node has, sorted for many (a hostile object of 100,000 members must not take n²).
    void check_plain(const std::vector<MemberSpan>& record, size_t from) {
        const size_t n = record.size() - from;
        if (n <= 16) {
            for (size_t i = from; i < record.size(); ++i)
                for (size_t j = from; j < i; ++j)
                    if (record[i].key == record[j].key) spans_->plain = false;
            return;
        }
        std::vector<std::string_view> keys;
        keys.reserve(n);
        for (size_t i = from; i < record.size(); ++i) keys.push_back(record[i].key);
        std::sort(keys.begin(), keys.end());
        if (std::adjacent_find(keys.begin(), keys.end()) != keys.end()) spans_->plain = false;
    }

    void nodes(NodeTable& table) {
        if (spans_) spans_->nodes.clear();
        table.nodes.clear();
        if (visitor()) visitor()->restart();
        if (peek() != '[') return skip(1);
        const Sample sample{p_, table.items.size()};
        std::unique_ptr<Aside> aside;
        array(
            [&](size_t) {
                node(table);
                done_up_to(kReleaseEvery);
            },
            [&](size_t i) {
                if (i == kSampled && options_.threads >= 2 &&
                    static_cast<size_t>(end_ - sample.start) >= options_.split_at_least)
                    aside = start_aside(table, sample);
                return aside && joined_aside(aside, table);
            });
    }

    // One element of "nodes": into the table, or to the visitor.
    void node(NodeTable& table) {
        auto opened = [](NodeRecord& r) { r.is_object = true; };
        auto member = [&](NodeRecord& r, std::string_view key) { node_member(r, key, table); };
        if (!visitor()) return element(table.nodes.emplace_back(), opened, member, spans_ != nullptr);
        visited_ = NodeRecord{};
        const char* start = p_;
        element(visited_, opened, member, spans_ != nullptr);
        visitor()->visit(visited_, {offset(start), offset(p_)});
    }
    NodeVisitor* visitor() const { return options_.visitor; }

    void node_member(NodeRecord& r, std::string_view key, NodeTable& table) {
        if (key == "name") {
            if (peek() == '"')
                r.name = std::string(string(value_));
            else
                r.name.reset(), skip(3);
        } else if (key == "children") {
            if (!read_children_) return skip(3);
            r.children = indices(table);
        } else if (key == "matrix") {
            numbers(r.matrix);
        } else if (key == "translation") {
            numbers(r.translation);
        } else if (key == "rotation") {
            numbers(r.rotation);
        } else if (key == "scale") {
            numbers(r.scale);
        } else if (key == "mesh") {
            r.mesh = index_member();
        } else if (key == "skin" || key == "camera") {
            (key == "skin" ? r.has_skin : r.has_camera) = true;
            skip(3);
        } else if (key == "extensions") {
            r.extensions.clear();
            if (peek() != '{') return skip(3);
            // A repeated key stays where it first was, as in nlohmann's tree.
            object([&](std::string_view name) {
                if (std::find(r.extensions.begin(), r.extensions.end(), name) == r.extensions.end())
                    r.extensions.emplace_back(name);
                skip(4);
            });
        } else {
            skip(3);
        }
    }

    // Where the nodes array began: its first byte, and the table's items then (scenes read
    // before the nodes have some).
    struct Sample {
        const char* start;
        size_t items;
    };

    // What a node of the kSampled read since `sample` takes: bytes of text, and entries of
    // items.
    struct NodeSize {
        size_t text, items;
    };
    NodeSize sampled_node(const NodeTable& table, const Sample& sample) const {
        return {std::max<size_t>(1, static_cast<size_t>(p_ - sample.start) / kSampled),
                (table.items.size() - sample.items) / kSampled + 1};
    }

    // How many nodes `bytes` more text of nodes like `node` hold, held to what would take
    // kMaxTableRatio times those bytes: the text left may be far more than the array (a
    // large member after it), or hold much smaller "nodes" (a string of "{},{},...").
    static size_t nodes_in(const NodeSize& node, bool spans, size_t bytes) {
        const size_t record = sizeof(NodeRecord) + node.items * sizeof(int64_t) +
                              (spans ? sizeof(TextSpan) : 0);
        return std::min(bytes / node.text + bytes / node.text / 4, kMaxTableRatio * bytes / record);
    }
    // Nodes with names and transforms take 2.5 to 5 times their text.
    static constexpr size_t kMaxTableRatio = 8;

    // Room in `table` (its records unless a visitor takes them, and `spans`) for `n` more
    // nodes of `node`'s size, if it can be had. Grown by doubling instead, a table of
    // 100,000 nodes touched some 90 MB of fresh pages for 35 MB of records; what is
    // reserved but not used is never touched.
    static void reserve_for(NodeTable& table, bool records, NodeSpans* spans, const NodeSize& node, size_t n) {
        try {
            if (records) table.nodes.reserve(table.nodes.size() + n);
            table.items.reserve(table.items.size() + n * node.items);
            if (!spans) return;
            spans->nodes.reserve(spans->nodes.size() + n);
        } catch (const std::bad_alloc&) {  // they grow as they go instead
            keep_memory_reserve();
        }
    }
    static constexpr size_t kSampled = 32;

    // A large nodes array is read on two threads, once its first kSampled nodes are read
    // (`sample`): the second from what looks like an element's start halfway through the
    // rest of the text, `}` `,` `{`. Only when this scan reaches exactly that place
    // between two elements is the second thread's reading used (it is then what this one
    // would have read from there), else it is dropped: the place was inside a string, or
    // past the array. Null when no such place is found.
    std::unique_ptr<Aside> start_aside(NodeTable& table, const Sample& sample);
    // At an element's start: true when the aside began here and read the rest of the
    // array, now appended to `table` (and spans_), with p_ past its `]`. An aside passed,
    // or one that failed, is dropped and this scan goes on.
    bool joined_aside(std::unique_ptr<Aside>& aside, NodeTable& table);

    void scenes(NodeTable& table) {
        elements(
            table.scenes, [](IndexList&) {},
            [&](IndexList& roots, std::string_view key) {
                if (key == "nodes")
                    roots = indices(table);
                else
                    skip(3);
            });
    }

    IndexList indices(NodeTable& table) {
        IndexList list;
        if (peek() != '[') {
            skip(3);
            list.shape = IndexList::Shape::not_array;
            return list;
        }
        list.shape = IndexList::Shape::items;
        list.begin = static_cast<uint32_t>(table.items.size());
        array([&](size_t) {
            const char* start = p_;
            if (!number() || std::memchr(start, '.', p_ - start) || has_exponent_in(start, p_)) throw Defer{};
            int64_t v = 0;
            auto [ptr, ec] = std::from_chars(start, p_, v);
            if (ec != std::errc() || ptr != p_) throw Defer{};  // past 64 bits
            table.items.push_back(v);
        });
        list.end = static_cast<uint32_t>(table.items.size());
        return list;
    }

    // An unsigned integer as nlohmann reads one: digits only ("-0" is a signed integer
    // there), within 64 bits (past them it is a float).
    IndexMember index_member() {
        IndexMember m;
        m.shape = IndexMember::Shape::other;
        const char* start = p_;
        if (!number()) {
            skip(3);
            return m;
        }
        in_range(start, p_);
        if (std::find_if(start, p_, [](char c) { return c < '0' || c > '9'; }) != p_) return m;
        if (auto [ptr, ec] = std::from_chars(start, p_, m.index); ec == std::errc() && ptr == p_)
            m.shape = IndexMember::Shape::index;
        return m;
    }

    template <size_t N>
    void numbers(NumberMember<N>& member) {
        member.open(peek() == '[');
        if (peek() != '[') return skip(3);
        size_t count = array([&](size_t i) {
            if (double v; plain_number(v)) return member.element(i, v);
            const char* start = p_;
            if (!number()) {
                skip(4);
                return member.element(i, std::nullopt);
            }
            member.element(i, to_double(start, p_));
        });
        member.close(count);
    }


    // A number read by from_chars alone, when what it took is a JSON number that ends
    // there; false (nothing consumed) for anything else, which number() and to_double then
    // read, check and word. Checking the grammar first cost as much as the conversion: a
    // matrix is 16 numbers of some 19 characters, 100,000 matrices in a large file.
    // from_chars also takes "1.", ".5", "01", "1.e5", inf and nan, which JSON does not;
    // where it stops short of number() ("1e" read as 1, "1.5e+" as 1.5), what follows is no "," or
    // "]", which the array refuses as it would have.
    bool plain_number(double& v) {
        const char* s = p_;
        auto [ptr, ec] = std::from_chars(s, end_, v);
        if (ec != std::errc() || ptr == s) return false;
        auto digit = [](char c) { return c >= '0' && c <= '9'; };
        const char* d = s + (*s == '-');
        if (d == ptr || !digit(*d) || (*d == '0' && d + 1 < ptr && digit(d[1]))) return false;
        if (const void* dot = std::memchr(d, '.', static_cast<size_t>(ptr - d))) {
            const char* after = static_cast<const char*>(dot) + 1;
            if (after == ptr || !digit(*after)) return false;
        }
        if (integer_minus_zero(s, ptr)) v = 0.0;
        p_ = ptr;
        return true;
    }

    // "-0", which nlohmann reads as the integer 0, so +0 (not -0.0 as from_chars has it).
    static bool integer_minus_zero(const char* start, const char* stop) {
        return stop - start == 2 && start[0] == '-' && start[1] == '0';
    }

    // A number as nlohmann reads it.
    double to_double(const char* start, const char* stop) const {
        if (integer_minus_zero(start, stop)) return 0.0;
        double v = 0.0;
        auto [ptr, ec] = std::from_chars(start, stop, v);
        if (ec != std::errc() || ptr != stop) throw Defer{};  // out of range: the parser's message
        return v;
    }

    // Consumes a number token if one starts here; false (nothing consumed) if none does.
    bool number() {
        const char* q = p_;
        if (q < end_ && *q == '-') ++q;
        if (q >= end_) return false;
        if (*q == '0') {
            ++q;
        } else if (*q >= '1' && *q <= '9') {
            while (q < end_ && *q >= '0' && *q <= '9') ++q;
        } else {
            if (q != p_) throw Defer{};  // a lone '-'
            return false;
        }
        if (q < end_ && *q == '.') {
            ++q;
            if (!digits(q)) throw Defer{};
        }
        if (q < end_ && (*q == 'e' || *q == 'E')) {
            ++q;
            if (q < end_ && (*q == '+' || *q == '-')) ++q;
            if (!digits(q)) throw Defer{};
        }
        p_ = q;
        return true;
    }
    bool digits(const char*& q) const {
        const char* start = q;
        while (q < end_ && *q >= '0' && *q <= '9') ++q;
        return q > start;
    }

    // Any value, checked and dropped. `depth` counts the containers around it: one that is
    // a container itself at kMaxDepth would be the one too deep.
    void skip(int depth) {
        if (depth >= kMaxDepth && (peek() == '{' || peek() == '[')) throw Defer{};
        switch (peek()) {
            case '{': return object([&](std::string_view) { skip(depth + 1); });
            case '[': array([&](size_t) { skip(depth + 1); }); return;
            case '"': string(value_); return;
            case 't': return literal("true");
            case 'f': return literal("false");
            case 'n': return literal("null");
            default: {
                const char* start = p_;
                if (!number()) throw Defer{};
                in_range(start, p_);
            }
        }
    }

    // A number past double range (1e400; underflow too, to be sure) is the parser's to
    // decide and word. Only one with an exponent or hundreds of digits can be.
    void in_range(const char* start, const char* stop) const {
        if (stop - start < 300 && !has_exponent_in(start, stop)) return;
        double v = 0.0;
        if (std::from_chars(start, stop, v).ec != std::errc()) throw Defer{};
    }
    static bool has_exponent_in(const char* start, const char* stop) {
        for (const char* q = start; q < stop; ++q)
            if (*q == 'e' || *q == 'E') return true;
        return false;
    }
    void literal(std::string_view word) {
        if (static_cast<size_t>(end_ - p_) < word.size() || std::string_view(p_, word.size()) != word) throw Defer{};
        p_ += word.size();
    }

    // A string's content: a view of the text when it has no escapes, else decoded into
    // `buffer`. UTF-8 is checked as RFC 3629 has it (no overlong forms, no surrogates).
    std::string_view string(std::string& buffer) {
        expect('"');
        const char* start = p_;
        bool escaped = false;
        for (;;) {
            if (p_ >= end_) throw Defer{};
            auto c = static_cast<unsigned char>(*p_);
            if (c == '"') break;
            if (c < 0x20) throw Defer{};
            if (c == '\\') {
                if (!escaped) buffer.assign(start, p_);
                escaped = true;
                ++p_;
                escape(buffer);
                continue;
            }
            const char* from = p_;
            if (c < 0x80)
                ++p_;
            else
                utf8(c);
            if (escaped) buffer.append(from, p_);
        }
        std::string_view out = escaped ? std::string_view(buffer) : std::string_view(start, p_ - start);
        ++p_;
        return out;
    }
    void utf8(unsigned char) {
        const size_t n = utf8_sequence_length(p_, end_);
        if (n == 0) throw Defer{};
        p_ += n;
    }
    void escape(std::string& out) {
        if (!append_json_escape(p_, end_, out)) throw Defer{};
    }

    const char* begin_;
    const char* p_;
    const char* end_;
    const char* released_ = begin_;  // done_with has been told of the text before it
    NodeSpans* spans_;  // null: nothing recorded
    ScanOptions options_;
    const std::atomic<bool>* abandon_ = nullptr;  // the second thread's stop
    size_t nodes_aside_ = 0;
    bool read_children_ = true;
    NodeRecord visited_;       // the node being read for the visitor
    std::vector<MemberSpan> checked_;  // the members of the node being read, to check them
    std::string key_, value_;  // decoded strings with escapes
};

// The rest of a nodes array, read on a thread of its own into a table and spans of its own.
struct Aside {
    const char* from = nullptr;  // the element it starts at
    const char* end = nullptr;   // past the array's `]`, once read
    bool ok = false;
    std::atomic<bool> abandon{false};
    size_t max_nodes = 0, count = 0;  // it may read, and it read
    const char* released = nullptr;   // done_with was told of its text before this
    NodeTable table;
    NodeSpans spans;
    std::unique_ptr<NodeVisitor> visitor;  // the part of the scan's visitor, if it has one
    std::thread thread;

    ~Aside() {
        abandon = true;
        if (thread.joinable()) thread.join();
    }
};

std::unique_ptr<Aside> Scanner::start_aside(NodeTable& table, const Sample& sample) {
    // `}` `,` `{`, white space between, within 64 KiB of the middle of what is left.
    const char* q = p_ + (end_ - p_) / 2;
    const char* const limit = std::min(end_, q + (size_t{64} << 10));
    const char* from = nullptr;
    while (!from && q < limit) {
        q = static_cast<const char*>(std::memchr(q, '}', static_cast<size_t>(limit - q)));
        if (!q) return nullptr;
        const char* r = ++q;
        auto blank = [&] {
            while (r < end_ && (*r == ' ' || *r == '\n' || *r == '\r' || *r == '\t')) ++r;
        };
        blank();
        if (r >= end_ || *r != ',') continue;
        ++r;
        blank();
        if (r < end_ && *r == '{') from = r;
    }
    if (!from) return nullptr;
    auto aside = std::make_unique<Aside>();
    aside->from = from;
    // Reserved here, the second thread's tables come from this thread's malloc arena, to
    // which they return once merged: from its own, they would stay there, unused, as
    // fresh pages were taken for the rest of the work. Its room is all it may take
    // (rest_of_nodes).
    const NodeSize node = sampled_node(table, sample);
    const bool records = !visitor();
    aside->max_nodes = nodes_in(node, spans_, static_cast<size_t>(end_ - from));
    reserve_for(table, records, spans_, node, nodes_in(node, spans_, static_cast<size_t>(end_ - p_)));
    reserve_for(aside->table, records, spans_ ? &aside->spans : nullptr, node, aside->max_nodes);
    ScanOptions options = options_;  // but one thread, and the visitor's part
    options.threads = 1;
    if (visitor()) {
        aside->visitor = visitor()->part();
        options.visitor = aside->visitor.get();
    }
    Aside* a = aside.get();
    const std::string_view text(begin_, static_cast<size_t>(end_ - begin_));
    NodeSpans* spans = spans_ ? &a->spans : nullptr;
    try {
        a->thread = std::thread([a, text, spans, options] {
            try {
                Scanner scanner(text, spans, options);
                a->end = scanner.rest_of_nodes(a->from, a->table, a->abandon, a->max_nodes, a->count);
                a->released = scanner.released();
                a->ok = true;
            } catch (...) {  // Defer, or out of memory: this thread's scan goes on alone
                a->ok = false;
                keep_memory_reserve();
            }
        });
    } catch (const std::system_error&) {  // no thread to be had
        return nullptr;
    }
    return aside;
}

bool Scanner::joined_aside(std::unique_ptr<Aside>& aside, NodeTable& table) {
    if (p_ < aside->from) return false;
    const bool here = p_ == aside->from;
    if (here) aside->thread.join();
    if (!here || !aside->ok) {
        aside.reset();
        return false;
    }
    const auto items = static_cast<uint32_t>(table.items.size());
    table.items.insert(table.items.end(), aside->table.items.begin(), aside->table.items.end());
    if (visitor()) visitor()->append(*aside->visitor, items);
    table.nodes.reserve(table.nodes.size() + aside->table.nodes.size());
    for (NodeRecord& r : aside->table.nodes) {
        if (r.children.shape == IndexList::Shape::items) {
            r.children.begin += items;
            r.children.end += items;
        }
        table.nodes.push_back(std::move(r));
    }
    if (spans_) {
        NodeSpans& s = aside->spans;
        spans_->nodes.insert(spans_->nodes.end(), s.nodes.begin(), s.nodes.end());
        spans_->plain = spans_->plain && s.plain;
    }
    nodes_aside_ = aside->count;
    done_up_to(0);  // this thread's part; the other's was told of by it, up to `released`
    released_ = aside->released;
    p_ = aside->end;
    aside.reset();
    return true;
}

}  // namespace

std::optional<ScannedNodes> scan_node_table(std::string_view text, const ScanOptions& options) {
    try {
        return Scanner(text, nullptr, options).document();
    } catch (const Defer&) {
        return std::nullopt;
    }
}

bool scan_node(std::string_view element, NodeRecord& out) {
    try {
        Scanner(element, nullptr).node_at({0, element.size()}, &out, nullptr);
        return true;
    } catch (const Defer&) {
        return false;
    }
}

bool scan_node(std::string_view text, TextSpan at, NodeRecord& out, std::vector<MemberSpan>& members) {
    NodeSpans plain;  // its `plain` only: whether a key repeats or has escapes
    try {
        Scanner(text, &plain).node_at(at, &out, &members);
    } catch (const Defer&) {
        return false;
    }
    return plain.plain;
}

bool scan_node_members(std::string_view text, TextSpan at, std::vector<MemberSpan>& members) {
    NodeSpans plain;
    try {
        Scanner(text, &plain).node_at(at, nullptr, &members);
    } catch (const Defer&) {
        return false;
    }
    return plain.plain;
}

std::optional<ScannedNodes> scan_node_table(std::string_view text, NodeSpans& spans, const ScanOptions& options) {
    spans = NodeSpans{};
    try {
        return Scanner(text, &spans, options).document();
    } catch (const Defer&) {
        return std::nullopt;
    }
}

namespace {

// The top-level members for which `parse(key)` holds, parsed into `out`; null for the others
// when `placeholders`.
template <class Parse>
bool parse_members(std::string_view text, const NodeSpans& spans, Parse&& parse, bool placeholders,
                   nlohmann::ordered_json& out) {
    out = nlohmann::ordered_json::object();
    for (const MemberSpan& m : spans.top_level) {
        if (!parse(m.key)) {
            if (placeholders) out[std::string(m.key)] = nullptr;
            continue;
        }
        std::string_view value = text.substr(m.value.begin, m.value.end - m.value.begin);
        std::optional<nlohmann::ordered_json> parsed = parse_json_quickly(value);
        if (!parsed) parsed = nlohmann::ordered_json::parse(value, nullptr, false);
        if (parsed->is_discarded()) return false;
        out[std::string(m.key)] = std::move(*parsed);
    }
    return true;
}

}  // namespace

bool parse_top_level_members(std::string_view text, const NodeSpans& spans, std::initializer_list<std::string_view> keys,
                             nlohmann::ordered_json& out) {
    return parse_members(
        text, spans, [&](std::string_view key) { return std::find(keys.begin(), keys.end(), key) != keys.end(); }, false,
        out);
}

bool parse_top_level_members_but(std::string_view text, const NodeSpans& spans, std::string_view left_out,
                                 nlohmann::ordered_json& out) {
    return parse_members(text, spans, [&](std::string_view key) { return key != left_out; }, true, out);
}

}  // namespace shrt
