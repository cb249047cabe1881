#include "fbx/fbx_check.h"

#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <functional>
#include <memory>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "errors.h"

namespace valo {

namespace {

/** "Kaydara FBX Binary  ", 0x00 0x1A 0x00, then the version (32-bit, little-endian) at byte 23. */
constexpr std::size_t kBinaryHeader = 27;

std::uint32_t le32(const std::uint8_t* p) { return p[0] | (p[1] << 8) | (p[2] << 16) | (static_cast<std::uint32_t>(p[3]) << 24); }
std::uint32_t be32(const std::uint8_t* p) { return (static_cast<std::uint32_t>(p[0]) << 24) | (p[1] << 16) | (p[2] << 8) | p[3]; }
std::uint64_t le64(const std::uint8_t* p) { return le32(p) | (static_cast<std::uint64_t>(le32(p + 4)) << 32); }

/** A record name for a message: printable ASCII, at most 40 characters. */
std::string shownName(const std::uint8_t* p, std::size_t n) {
  std::string s;
  for (std::size_t i = 0; i < n && i < 40; ++i) s += p[i] >= 0x20 && p[i] < 0x7f ? static_cast<char>(p[i]) : '?';
  if (n > 40) s += "...";
  return s.empty() ? "(unnamed)" : s;
}

std::string str(std::uint64_t v) { return std::to_string(v); }

/**
 * The model hierarchy, from Objects' Model records and Connections' "OO" links between them.
 * Assimp's converter (and valo's Loader after it) recurses once per level and once per link:
 * a chain of models a few thousand deep overflows the stack, a cycle recurses for ever, and
 * a model with many parents is converted once under each of them. Ids are the raw bytes of
 * the id property (binary) or the id token's text (ASCII), viewed in the file, not copied.
 */
class Hierarchy {
 public:
  void model(std::string_view id) { models_.push_back(id); }
  void link(std::string_view child, std::string_view parent) { links_.push_back({child, parent}); }

  /** Throws through `fail` (a message) on a cycle, a chain deeper than the limit, or too many converted nodes. */
  template <typename Fail>
  void check(const Fail& fail, const std::function<std::string(std::string_view)>& shown) const {
    if (links_.empty()) return;
    std::unordered_map<std::string_view, std::uint32_t> index;
    std::vector<std::string_view> ids;  // each id once
    index.reserve(models_.size());
    for (const auto id : models_)
      if (index.emplace(id, static_cast<std::uint32_t>(ids.size())).second) ids.push_back(id);
    const std::uint32_t n = static_cast<std::uint32_t>(ids.size());
    // Parent to children, as offsets into one array (no vector per model).
    std::vector<std::uint32_t> first(n + 1, 0), parents(n, 0), child;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
    for (const auto& [c, p] : links_) {
      const auto ci = index.find(c), pi = index.find(p);
      if (ci == index.end() || pi == index.end()) continue;  // to the root, or not between models
      edges.push_back({pi->second, ci->second});
      ++first[pi->second + 1];
      ++parents[ci->second];
    }
    for (std::uint32_t i = 0; i < n; ++i) first[i + 1] += first[i];
    child.resize(edges.size());
    std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
    for (const auto& [p, c] : edges) child[fill[p]++] = c;
    // Kahn's order from the models under the root: the longest chain, and how many nodes
    // the converter makes (a model under two parents is made twice).
    std::vector<std::uint32_t> depth(n, 1), ready, left = parents;
    std::vector<std::uint64_t> copies(n, 0);
    for (std::uint32_t i = 0; i < n; ++i)
      if (parents[i] == 0) ready.push_back(i), copies[i] = 1;
    std::uint64_t done = 0, made = 0;
    while (!ready.empty()) {
      const std::uint32_t m = ready.back();
      ready.pop_back();
      ++done;
      made += copies[m];
      if (depth[m] > kMaxFbxHierarchyDepth) {
        fail("its models nest deeper than " + str(kMaxFbxHierarchyDepth) + " levels (model " + shown(ids[m]) + " is " + str(depth[m]) + " deep)");
      }
      if (made > kMaxFbxHierarchyNodes) fail("its models, each under each of its parents, make more than " + str(kMaxFbxHierarchyNodes) + " nodes");
      for (std::uint32_t k = first[m]; k < first[m + 1]; ++k) {
        const std::uint32_t c = child[k];
        depth[c] = std::max(depth[c], depth[m] + 1);
        copies[c] = std::min<std::uint64_t>(copies[c] + copies[m], kMaxFbxHierarchyNodes + 1);
        if (--left[c] == 0) ready.push_back(c);
      }
    }
    if (done < n) {
      for (std::uint32_t i = 0; i < n; ++i)
        if (left[i] > 0) fail("its models' parent links form a cycle (model " + shown(ids[i]) + " is in it or under it)");
    }
  }

 private:
  std::vector<std::string_view> models_;
  std::vector<std::pair<std::string_view, std::string_view>> links_;
};

class BinaryWalk {
 public:
  BinaryWalk(const std::uint8_t* b, std::uint64_t size, std::uint32_t version, std::string file)
      : b_(b), size_(size), wide_(version >= 7500), w_(wide_ ? 8 : 4), head_(3 * w_ + 1), version_(version), file_(std::move(file)) {}
  ~BinaryWalk() {
    if (zlib_) inflateEnd(&z_);
  }
  BinaryWalk(const BinaryWalk&) = delete;
  BinaryWalk& operator=(const BinaryWalk&) = delete;

  void run() {
    std::uint64_t at = kBinaryHeader;
    for (;;) {
      if (size_ - at < head_) {
        fail("the file ends at byte " + str(size_) + " without the null record that closes the top level (it may be truncated)");
      }
      if (word(at) == 0) break;
      at = record(at, size_, 0, Section::None);
    }
    for (std::uint64_t i = at; i < at + head_; ++i)
      if (b_[i]) fail("the null record at byte " + str(at) + " that closes the top level is not all zeros");
    // The footer after it (padding, a version and magic bytes) is read by no one.
    hierarchy_.check([&](const std::string& why) { fail(why); }, [](std::string_view id) {
      const auto* p = reinterpret_cast<const std::uint8_t*>(id.data());
      if (id.size() == 9 && p[0] == 'L') return std::to_string(static_cast<std::int64_t>(le64(p + 1)));
      if (id.size() >= 5 && p[0] == 'S') return shownName(p + 5, id.size() - 5);
      return std::string("(an id of type ") + static_cast<char>(p[0]) + ")";
    });
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    const bool plausible = version_ >= 2000 && version_ < 20000;
    throw ValoError("FBX_DAMAGED", file_ + ": the binary FBX " + (plausible ? str(version_) : "(unreadable version)") + " file is damaged: " + why +
                                       ". Export it again, and make sure it was copied as a binary file, not as text.");
  }

  /** "record NAME at byte N", for messages: the record's header and name are known to be in the file. */
  std::string owner(std::uint64_t at) const { return "record " + shownName(b_ + at + head_, b_[at + 3 * w_]) + " at byte " + str(at); }

  /** A 32-bit field before 7500, a 64-bit one from 7500; the caller knows it is in the file. */
  std::uint64_t word(std::uint64_t at) const { return wide_ ? le64(b_ + at) : le32(b_ + at); }

  enum class Section { None, Objects, Connections };

  /**
   * The record at `at` (its header known to fit before `limit`), in `section` (a child of
   * the top-level Objects or Connections record); returns where it ends.
   */
  std::uint64_t record(std::uint64_t at, std::uint64_t limit, int depth, Section section) {
    const std::uint64_t end = word(at);
    const std::uint64_t count = word(at + w_);
    const std::uint64_t listLen = word(at + 2 * w_);
    const std::uint8_t nameLen = b_[at + 3 * w_];
    const std::uint64_t nameAt = at + head_;
    // Messages are made only when one is needed: the walk itself builds no strings.
    const auto where = [&] { return " at byte " + str(at); };
    const auto name = [&] { return owner(at); };
    if (end <= at) fail("the record" + where() + " ends at byte " + str(end) + ", before its start");
    if (end < nameAt) fail("the record" + where() + " ends at byte " + str(end) + ", inside its own " + str(head_) + "-byte header");
    if (end > limit) {
      fail("the record" + where() + " ends at byte " + str(end) + ", past " + (depth == 0 ? "the end of the file at byte " + str(size_) : "the end of its parent's nested list at byte " + str(limit)));
    }
    if (nameLen > end - nameAt) fail("the name of the record" + where() + " runs past the record's end at byte " + str(end));
    if (depth > kMaxFbxDepth) fail(name() + " nests deeper than " + str(kMaxFbxDepth) + " levels");
    const std::uint64_t listAt = nameAt + nameLen;
    if (listLen > end - listAt) fail(name() + ": its property list of " + str(listLen) + " bytes runs past the record's end at byte " + str(end));
    const std::uint64_t listEnd = listAt + listLen;
    // Every property takes its type code and at least one byte.
    if (count > listLen / 2) fail(name() + ": " + str(count) + " properties cannot fit in its property list of " + str(listLen) + " bytes");
    std::uint64_t p = listAt;
    std::uint64_t starts[4] = {listEnd, listEnd, listEnd, listEnd};  // where the first three properties start, and the fourth (or the end)
    for (std::uint64_t i = 0; i < count; ++i) {
      if (i < 4) starts[i] = p;
      p = property(p, listEnd, at);
    }
    if (p != listEnd) fail(name() + ": its " + str(count) + " properties end at byte " + str(p) + ", not at byte " + str(listEnd) + " where its property list length says");
    const std::string_view recordName(reinterpret_cast<const char*>(b_ + nameAt), nameLen);
    const auto prop = [&](int k) { return std::string_view(reinterpret_cast<const char*>(b_ + starts[k]), starts[k + 1] - starts[k]); };
    if (section == Section::Objects && recordName == "Model" && count >= 1) hierarchy_.model(prop(0));
    if (section == Section::Connections && (recordName == "C" || recordName == "Connect") && count >= 3 && prop(0) == std::string_view("S\2\0\0\0OO", 7)) {
      hierarchy_.link(prop(1), prop(2));
    }
    const Section inner = depth > 0 ? Section::None : recordName == "Objects" ? Section::Objects : recordName == "Connections" ? Section::Connections : Section::None;
    if (listEnd == end) return end;
    // A nested list: records, then a null record.
    if (end - listEnd < head_) fail(name() + ": the " + str(end - listEnd) + " bytes after its properties cannot hold the " + str(head_) + "-byte null record that ends a nested list");
    const std::uint64_t listClose = end - head_;
    std::uint64_t q = listEnd;
    while (q < listClose) {
      if (listClose - q < head_) fail(name() + ": its nested list has " + str(listClose - q) + " bytes at byte " + str(q) + ", too few for a record");
      if (word(q) == 0) fail(name() + ": a null record at byte " + str(q) + " ends its nested list before the record's end at byte " + str(end));
      q = record(q, listClose, depth + 1, inner);
    }
    for (std::uint64_t i = listClose; i < end; ++i)
      if (b_[i]) fail(name() + ": the null record at byte " + str(listClose) + " that ends its nested list is not all zeros");
    return end;
  }

  /** The property at `p` (before `limit`, the end of its record's property list); returns where it ends. */
  std::uint64_t property(std::uint64_t p, std::uint64_t limit, std::uint64_t record) {
    const auto owner = [&] { return this->owner(record); };
    if (p >= limit) fail(owner() + ": its property list ends at byte " + str(limit) + " before its last property");
    const char type = static_cast<char>(b_[p]);
    const std::uint64_t left = limit - p - 1;
    const auto fixed = [&](std::uint64_t n) {
      if (n > left) fail(owner() + ": the '" + std::string(1, type) + "' property at byte " + str(p) + " runs past the record's property list at byte " + str(limit));
      return p + 1 + n;
    };
    switch (type) {
      case 'C': case 'B': case 'Z': return fixed(1);  // B and Z: byte values (MotionBuilder audio), as the TS reader takes them
      case 'Y': return fixed(2);
      case 'I': case 'F': return fixed(4);
      case 'D': case 'L': return fixed(8);
      case 'S': case 'R': {
        fixed(4);
        const std::uint64_t len = le32(b_ + p + 1);
        if (len > left - 4) fail(owner() + ": the " + (type == 'S' ? "string" : "raw data") + " at byte " + str(p) + " (" + str(len) + " bytes) runs past the record's property list at byte " + str(limit));
        return p + 5 + len;
      }
      case 'f': case 'd': case 'l': case 'i': case 'b': case 'c': {
        fixed(12);
        const std::uint64_t n = le32(b_ + p + 1);
        const std::uint32_t encoding = le32(b_ + p + 5);
        const std::uint64_t packed = le32(b_ + p + 9);
        const std::uint64_t elem = type == 'd' || type == 'l' ? 8 : type == 'b' || type == 'c' ? 1 : 4;
        const std::uint64_t bytes = n * elem;
        const auto array = [&] { return owner() + ": the '" + std::string(1, type) + "' array at byte " + str(p) + " (" + str(n) + " elements)"; };
        if (packed > left - 12) fail(array() + " holds " + str(packed) + " bytes, which run past the record's property list at byte " + str(limit));
        if (encoding == 0) {
          if (packed != bytes) fail(array() + " is stored uncompressed in " + str(packed) + " bytes; " + str(n) + " elements take " + str(bytes));
        } else if (encoding == 1) {
          if (bytes > kMaxFbxArrayBytes) fail(array() + " would take " + str(bytes) + " bytes, more than the 1 GiB an array may have");
          // Deflate expands at most about 1032:1; a larger claim cannot be true.
          if (bytes > packed * 1032 + 1024) fail(array() + " claims " + str(bytes) + " bytes, which " + str(packed) + " compressed bytes cannot hold");
          inflateCheck(p + 13, packed, bytes, array);
        } else {
          fail(array() + " has encoding " + str(encoding) + "; arrays are stored plain (0) or zlib-compressed (1)");
        }
        return p + 13 + packed;
      }
      default: {
        static const char hex[] = "0123456789abcdef";
        const std::uint8_t c = b_[p];
        fail(owner() + ": unknown property type code 0x" + std::string{hex[c >> 4], hex[c & 15]} + " at byte " + str(p));
      }
    }
  }

  /** Inflates the zlib stream at `at` into scratch space: it must end, and give exactly `expected` bytes. */
  template <typename What>
  void inflateCheck(std::uint64_t at, std::uint64_t packed, std::uint64_t expected, const What& what) {
    if (!zlib_) {
      std::memset(&z_, 0, sizeof z_);
      if (inflateInit(&z_) != Z_OK) throw std::bad_alloc();
      zlib_ = true;
      scratch_.reset(new Bytef[kScratch]);
    } else if (inflateReset(&z_) != Z_OK) {
      throw std::bad_alloc();
    }
    z_.next_in = const_cast<Bytef*>(b_ + at);
    z_.avail_in = static_cast<uInt>(packed);  // at most 2^32 - 1: a 32-bit field
    std::uint64_t out = 0;
    for (;;) {
      z_.next_out = scratch_.get();
      z_.avail_out = kScratch;
      const int r = inflate(&z_, Z_NO_FLUSH);
      out += kScratch - z_.avail_out;
      if (out > expected) fail(what() + " inflates to more than the " + str(expected) + " bytes its length says");
      if (r == Z_STREAM_END) break;
      if (r == Z_OK) continue;
      if (r == Z_BUF_ERROR && z_.avail_in == 0) fail(what() + ": its zlib stream stops after " + str(out) + " of " + str(expected) + " bytes (its " + str(packed) + " bytes end mid-stream)");
      fail(what() + ": its zlib stream is damaged (" + (z_.msg ? z_.msg : "zlib error " + std::to_string(r)) + ")");
    }
    if (out != expected) fail(what() + " inflates to " + str(out) + " bytes, not the " + str(expected) + " its length says");
  }

  static constexpr uInt kScratch = 1 << 16;
  const std::uint8_t* b_;
  std::uint64_t size_;
  bool wide_;
  std::uint64_t w_, head_;
  std::uint32_t version_;
  std::string file_;
  Hierarchy hierarchy_;
  z_stream z_{};
  bool zlib_ = false;
  std::unique_ptr<Bytef[]> scratch_;
};

/**
 * The ASCII form as Assimp 5.2 reads it (code/AssetLib/FBX/FBXTokenizer.cpp, FBXParser.cpp):
 * tokens are `"strings"` (which may span lines), `;` comments, `{ } , :` and bare words; a
 * word right before `:` is a key. A scope is a list of elements; an element is a key, values
 * separated by commas (Assimp lets a comma go missing between values on consecutive lines)
 * and an optional `{ scope }`. On top of Assimp's own rules: braces balance and nest at most
 * kMaxFbxDepth deep, words that start like numbers are numbers, and an array `*N { a: ... }`
 * holds exactly N values (Assimp reserves N elements before it counts them).
 */
class AsciiWalk {
 public:
  AsciiWalk(const char* s, std::size_t n, std::string file) : s_(s), n_(n), file_(std::move(file)) {
    // A UTF-8 byte order mark is no token.
    if (n_ >= 3 && std::memcmp(s_, "\xEF\xBB\xBF", 3) == 0) i_ = 3;
  }

  void run() {
    Token t = scope(0, nullptr, Section::None);
    if (t.type == Token::Close) fail("a '}' at line " + str(t.line) + " closes nothing (a '{' before it is missing)");
    hierarchy_.check([&](const std::string& why) { fail(why); }, [&](std::string_view id) { return text(Token{Token::Data, static_cast<std::size_t>(id.data() - s_), id.size(), 0, 0}); });
  }

 private:
  struct Token {
    enum Type { End, Key, Data, Open, Close, Comma } type = End;
    std::size_t at = 0, len = 0;
    std::uint64_t line = 0;       // as people count lines, for messages
    std::uint64_t assimpLine = 0;  // as Assimp counts them: every CR, LF and FF
  };

  [[noreturn]] void fail(const std::string& why) const {
    throw ValoError("FBX_DAMAGED", file_ + ": the ASCII FBX file is damaged: " + why + ". Export it again.");
  }

  std::string text(const Token& t) const {
    std::string v(s_ + t.at, std::min<std::size_t>(t.len, 40));
    for (auto& c : v)
      if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
    return t.len > 40 ? v + "..." : v;
  }

  static bool space(char c) { return c == ' ' || c == '\t'; }
  static bool lineEnd(char c) { return c == '\n' || c == '\r' || c == '\f'; }

  void newline(char c) {
    ++assimpLine_;
    if (c == '\n') ++line_;
  }

  Token next() {
    for (;;) {
      if (i_ >= n_) return {Token::End, i_, 0, line_, assimpLine_};
      const char c = s_[i_];
      if (lineEnd(c)) {
        newline(c);
        ++i_;
      } else if (space(c)) {
        ++i_;
      } else if (c == ';') {
        while (i_ < n_ && !lineEnd(s_[i_])) ++i_;
      } else {
        break;
      }
    }
    Token t{Token::Data, i_, 1, line_, assimpLine_};
    const char c = s_[i_];
    switch (c) {
      case '{': ++i_; t.type = Token::Open; return t;
      case '}': ++i_; t.type = Token::Close; return t;
      case ',': ++i_; t.type = Token::Comma; return t;
      case ':': fail("a ':' at line " + str(line_) + " follows no name");
      case '"': {
        for (std::size_t j = i_ + 1; j < n_; ++j) {
          if (s_[j] == '"') {
            t.len = j + 1 - i_;
            i_ = j + 1;
            return t;
          }
          if (lineEnd(s_[j])) newline(s_[j]);
        }
        fail("the string that starts at line " + str(t.line) + " is never closed");
      }
      default: break;
    }
    std::size_t j = i_;
    while (j < n_ && !space(s_[j]) && !lineEnd(s_[j]) && std::strchr("{},:;\"", s_[j]) == nullptr) ++j;
    t.len = j - i_;
    i_ = j;
    if (j < n_ && s_[j] == '"') fail("a '\"' at line " + str(line_) + " starts a string inside the word " + text(t));
    if (j < n_ && s_[j] == ':') {
      ++i_;
      t.type = Token::Key;
    } else {
      checkWord(t);
    }
    return t;
  }

  /** A word that starts like a number is one (1.#INF and the like, as MSVC prints them, pass). */
  void checkWord(const Token& t) const {
    const char* p = s_ + t.at;
    const char* e = p + t.len;
    const auto digit = [](char c) { return c >= '0' && c <= '9'; };
    const bool sign = *p == '-' || *p == '+';
    const char first = sign ? (p + 1 < e ? p[1] : '\0') : *p;
    if (!(digit(first) || first == '.' || (sign && first == '\0'))) return;  // a word: T, Y, nan, -inf
    const char* q = sign ? p + 1 : p;
    const char* d0 = q;
    while (q < e && digit(*q)) ++q;
    bool digits = q > d0;
    if (q < e && *q == '.') {
      ++q;
      if (q < e && *q == '#' && digits) return;  // 1.#INF, -1.#IND, 1.#QNAN
      const char* f0 = q;
      while (q < e && digit(*q)) ++q;
      digits = digits || q > f0;
    }
    if (digits && q < e && (*q == 'e' || *q == 'E')) {
      ++q;
      if (q < e && (*q == '-' || *q == '+')) ++q;
      const char* x0 = q;
      while (q < e && digit(*q)) ++q;
      if (q == x0) digits = false;
    }
    if (!digits || q != e) fail("the value " + text(t) + " at line " + str(t.line) + " is not a number");
  }

  /**
   * A scope's elements, up to its '}' (or the end of the file at the top level, depth 0);
   * returns that token. `array` is the count of the `*N` array whose scope this is.
   */
  enum class Section { None, Objects, Connections };

  Token scope(int depth, const std::uint64_t* array, Section section) {
    Token t = next();
    if (depth == 0 && t.type == Token::End) fail("it holds no FBX nodes");
    std::uint64_t elements = 0;
    while (t.type != Token::Close) {
      if (t.type == Token::End) {
        if (depth == 0) break;
        fail("the file ends inside a '{' (" + str(depth) + " levels deep): a '}' is missing");
      }
      if (t.type != Token::Key) fail("found " + text(t) + " at line " + str(t.line) + " where a node's name (a word and a ':') was expected");
      ++elements;
      const bool values = array && t.len == 1 && s_[t.at] == 'a';
      if (array && !values) fail("the array at line " + str(t.line) + " holds a node " + text(t) + ", where only its values 'a: ...' belong");
      if (array && elements > 1) fail("the array at line " + str(t.line) + " has its values 'a:' twice");
      t = element(t, depth, values ? array : nullptr, section);
    }
    if (array && elements == 0) fail("the array that ends at line " + str(t.line) + " has no values 'a: ...'");
    return t;
  }

  /**
   * The element of `key`, read as Assimp's Element constructor reads it; returns the token
   * after it. `count`: the element is an array's values, and must hold this many.
   */
  Token element(const Token& key, int depth, const std::uint64_t* count, Section section) {
    std::uint64_t values = 0;
    std::string_view first[3];  // the first three values, for the model hierarchy
    const std::string_view name(s_ + key.at, key.len);
    const Section inner = depth > 0 ? Section::None : name == "Objects" ? Section::Objects : name == "Connections" ? Section::Connections : Section::None;
    std::uint64_t array = 0;
    bool isArray = false;
    const auto ends = [&] { fail("the file ends inside the node " + text(key) + " of line " + str(key.line) + " (it may be truncated)"); };
    Token t;
    for (;;) {
      t = next();
      if (t.type == Token::End) ends();
      if (t.type == Token::Data) {
        if (values == 0 && s_[t.at] == '*') {
          isArray = true;
          array = arrayCount(t);
        }
        if (values < 3) first[values] = std::string_view(s_ + t.at, t.len);
        ++values;
        const Token prev = t;
        t = next();
        if (t.type == Token::End) ends();
        // "some exporters are missing a comma on the next line": Assimp takes the value.
        if (t.type == Token::Data && t.assimpLine == prev.assimpLine + 1) {
          if (values < 3) first[values] = std::string_view(s_ + t.at, t.len);
          ++values;
          continue;
        }
        if (t.type == Token::Data) fail("two values, " + text(prev) + " and " + text(t) + ", at line " + str(t.line) + " have no ',' between them");
      }
      if (t.type == Token::Open) {
        if (depth + 1 > kMaxFbxDepth) fail("the nodes at line " + str(t.line) + " nest deeper than " + str(kMaxFbxDepth) + " levels");
        scope(depth + 1, isArray ? &array : nullptr, inner);
        isArray = false;
        t = next();
        break;
      }
      if (t.type == Token::Key || t.type == Token::Close) break;
    }
    if (isArray) fail("the array " + text(key) + " at line " + str(key.line) + " has no values '{ a: ... }'");
    if (section == Section::Objects && name == "Model" && values >= 1) hierarchy_.model(first[0]);
    if (section == Section::Connections && (name == "C" || name == "Connect") && values >= 3 && first[0] == "\"OO\"") hierarchy_.link(first[1], first[2]);
    if (count && values != *count) {
      fail("the array at line " + str(key.line) + " says it holds " + str(*count) + " values ('*" + str(*count) + "') but holds " + str(values));
    }
    return t;
  }

  std::uint64_t arrayCount(const Token& t) const {
    std::uint64_t v = 0;
    if (t.len < 2 || t.len > 11) fail("the array count " + text(t) + " at line " + str(t.line) + " is not a count ('*' and up to ten digits)");
    for (std::size_t k = 1; k < t.len; ++k) {
      const char c = s_[t.at + k];
      if (c < '0' || c > '9') fail("the array count " + text(t) + " at line " + str(t.line) + " is not a count ('*' and up to ten digits)");
      v = v * 10 + static_cast<std::uint64_t>(c - '0');
    }
    return v;
  }

  const char* s_;
  std::size_t n_;
  std::size_t i_ = 0;
  std::uint64_t line_ = 1, assimpLine_ = 1;
  std::string file_;
  Hierarchy hierarchy_;
};

/**
 * As src/fbx/preflight.ts looksUtf8Mangled: the whole file is valid UTF-8 with more than 16
 * characters from U+0080 to U+00FF or U+FFFD, what a binary file becomes when it is read as
 * Latin-1 (or as UTF-8 with replacement) and written back as UTF-8. Asked only of a file that
 * failed the walk.
 */
bool looksUtf8Mangled(const std::uint8_t* b, std::size_t n) {
  std::size_t marks = 0;
  for (std::size_t i = 0; i < n;) {
    const std::uint8_t c = b[i];
    const auto cont = [&](std::size_t k) { return i + k < n && (b[i + k] & 0xc0) == 0x80; };
    if (c < 0x80) {
      ++i;
    } else if (c >= 0xc2 && c <= 0xdf && cont(1)) {
      if (c <= 0xc3) ++marks;  // U+0080..U+00FF
      i += 2;
    } else if (c >= 0xe0 && c <= 0xef && cont(1) && cont(2)) {
      if ((c == 0xe0 && b[i + 1] < 0xa0) || (c == 0xed && b[i + 1] > 0x9f)) return false;  // overlong, surrogate
      if (c == 0xef && b[i + 1] == 0xbf && b[i + 2] == 0xbd) ++marks;  // U+FFFD
      i += 3;
    } else if (c >= 0xf0 && c <= 0xf4 && cont(1) && cont(2) && cont(3)) {
      if ((c == 0xf0 && b[i + 1] < 0x90) || (c == 0xf4 && b[i + 1] > 0x8f)) return false;
      i += 4;
    } else {
      return false;
    }
  }
  return marks > 16;
}

bool startsWith(const std::uint8_t* data, std::size_t size, const char* s) {
  const std::size_t n = std::strlen(s);
  return size >= n && std::memcmp(data, s, n) == 0;
}

}  // namespace

FbxKind sniffFbx(const std::uint8_t* data, std::size_t size, bool named_fbx) {
  if (startsWith(data, size, "Kaydara FBX Binary")) return FbxKind::Binary;
  if (named_fbx) return FbxKind::Ascii;
  // The TS reader's test (src/fbx/fbx-tree.ts sniffFormat), for a file named otherwise.
  const std::string head(reinterpret_cast<const char*>(data), std::min<std::size_t>(size, 4096));
  if (head.find("FBXVersion:") != std::string::npos || head.find("FBXHeaderExtension:") != std::string::npos) return FbxKind::Ascii;
  const auto project = head.find(" project file");
  if (project != std::string::npos && head.rfind("FBX ", project) != std::string::npos) return FbxKind::Ascii;
  return FbxKind::Other;
}

void checkBinaryFbx(const std::uint8_t* data, std::size_t size, const std::string& file) {
  if (size < kBinaryHeader) {
    throw ValoError("FBX_DAMAGED", file + ": the binary FBX file is damaged: it ends at byte " + str(size) + ", inside the " + str(kBinaryHeader) +
                                       "-byte header. Export it again, and make sure it was copied as a binary file, not as text.");
  }
  // As the TS reader sniffs: big-endian files carry the version big-endian; the sane reading wins.
  const std::uint32_t le = le32(data + 23), be = be32(data + 23);
  if (!(le >= 2000 && le < 20000) && be >= 2000 && be < 20000) {
    throw ValoError("FBX_BIG_ENDIAN", file + ": big-endian binary FBX " + str(be) +
                                          "; Assimp reads little-endian binary FBX only. To open it, re-export it as FBX 2011 or later, binary (FBX 7.x), from your modelling tool or "
                                          "the Autodesk FBX Converter.");
  }
  try {
    BinaryWalk(data, size, le, file).run();
  } catch (const ValoError&) {
    if (looksUtf8Mangled(data, size)) {
      throw ValoError("FBX_TEXT_MANGLED", file + ": this binary FBX file was saved as text: every byte above 0x7F was re-encoded as UTF-8, which destroys the data. Download or copy "
                                              "the original again in binary mode (for git, mark *.fbx as binary in .gitattributes).");
    }
    throw;
  }
}

void checkAsciiFbx(const std::uint8_t* data, std::size_t size, const std::string& file) {
  // Assimp reads the file as a C string: a NUL byte ends what it sees, and so what is checked.
  const void* nul = std::memchr(data, 0, size);
  const std::size_t n = nul ? static_cast<std::size_t>(static_cast<const std::uint8_t*>(nul) - data) : size;
  AsciiWalk(reinterpret_cast<const char*>(data), n, file).run();
}

FbxKind checkFbx(const std::uint8_t* data, std::size_t size, const std::string& file, bool named_fbx) {
  const FbxKind kind = sniffFbx(data, size, named_fbx);
  if (kind == FbxKind::Ascii && size >= kBinaryHeader) {
    // Assimp reads a binary file whose magic is damaged as ASCII: say what it is.
    static const char magic[] = "Kaydara FBX Binary";
    int same = 0;
    for (int i = 0; i < 18; ++i) same += data[i] == static_cast<std::uint8_t>(magic[i]);
    if (same >= 12) {
      throw ValoError("FBX_DAMAGED", file + ": the binary FBX file is damaged: its first bytes are not the \"Kaydara FBX Binary\" header. Export it again, and make sure it was "
                                         "copied as a binary file, not as text.");
    }
  }
  if (kind == FbxKind::Binary) checkBinaryFbx(data, size, file);
  else if (kind == FbxKind::Ascii) checkAsciiFbx(data, size, file);
  return kind;
}

}  // namespace valo
