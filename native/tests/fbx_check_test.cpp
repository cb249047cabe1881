// The structural check that runs before Assimp reads an FBX file (fbx/fbx_check.h): the
// default scene passes, as binary 7400 and rewritten here as 7500 (64-bit record headers);
// each way of damaging it is refused with FBX_DAMAGED naming the byte, before Assimp
// allocates or asserts. Every case mutates a copy of public/default/valo-default.fbx.
#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>

#include "errors.h"
#include "fbx/assimp_scene.h"
#include "fbx/fbx_check.h"

using namespace valo;

namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes defaultFbx() {
  std::ifstream in(VALO_PUBLIC "/default/valo-default.fbx", std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint64_t get(const Bytes& b, size_t at, int n) {
  std::uint64_t v = 0;
  for (int i = n - 1; i >= 0; --i) v = v << 8 | b[at + i];
  return v;
}
void put(Bytes& b, size_t at, std::uint64_t v, int n) {
  for (int i = 0; i < n; ++i) b[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}

/** A record of the test's own (trusting) reading of a whole file. */
struct Record {
  size_t at = 0, end = 0, listAt = 0, listEnd = 0;
  std::string name;
  std::vector<size_t> props;  // each property's type code
  std::vector<Record> children;
};

struct Tree {
  bool wide = false;
  std::vector<Record> top;
  size_t nullAt = 0;  // the top-level null record

  explicit Tree(const Bytes& b) {
    wide = get(b, 23, 4) >= 7500;
    size_t at = 27;
    while (get(b, at, w()) != 0) {
      top.push_back(read(b, at));
      at = top.back().end;
    }
    nullAt = at;
  }
  int w() const { return wide ? 8 : 4; }
  size_t head() const { return 3 * w() + 1; }

  Record read(const Bytes& b, size_t at) const {
    Record r;
    r.at = at;
    r.end = get(b, at, w());
    const size_t count = get(b, at + w(), w()), listLen = get(b, at + 2 * w(), w());
    const size_t nameLen = b[at + 3 * w()];
    r.name.assign(b.begin() + at + head(), b.begin() + at + head() + nameLen);
    r.listAt = at + head() + nameLen;
    r.listEnd = r.listAt + listLen;
    size_t p = r.listAt;
    for (size_t i = 0; i < count; ++i) {
      r.props.push_back(p);
      const char t = static_cast<char>(b[p]);
      if (t == 'S' || t == 'R') p += 5 + get(b, p + 1, 4);
      else if (std::string("fdlibc").find(t) != std::string::npos) p += 13 + get(b, p + 9, 4);
      else p += 1 + (t == 'Y' ? 2 : t == 'C' ? 1 : t == 'I' || t == 'F' ? 4 : 8);
    }
    if (r.listEnd < r.end)
      for (size_t q = r.listEnd; q < r.end - head();) {
        r.children.push_back(read(b, q));
        q = r.children.back().end;
      }
    return r;
  }

  /** The first record, depth first, that `pick` takes. */
  const Record* find(const std::function<bool(const Record&)>& pick) const {
    std::function<const Record*(const std::vector<Record>&)> in = [&](const std::vector<Record>& rs) -> const Record* {
      for (const auto& r : rs) {
        if (pick(r)) return &r;
        if (const Record* c = in(r.children)) return c;
      }
      return nullptr;
    };
    return in(top);
  }
  const Record& named(const std::string& name) const {
    const Record* r = find([&](const Record& x) { return x.name == name; });
    if (!r) throw std::runtime_error("no record " + name);
    return *r;
  }
};

/** The same tree with 64-bit record headers (FBX 7500): what Blender and the FBX SDK write from 7500 on. */
Bytes rewriteAs7500(const Bytes& b) {
  const Tree t(b);
  Bytes out(b.begin(), b.begin() + 27);
  put(out, 23, 7500, 4);
  std::function<void(const Record&)> write = [&](const Record& r) {
    const size_t at = out.size();
    out.resize(at + 25);
    put(out, at + 8, r.props.size(), 8);
    put(out, at + 16, r.listEnd - r.listAt, 8);
    out[at + 24] = static_cast<std::uint8_t>(r.name.size());
    out.insert(out.end(), r.name.begin(), r.name.end());
    out.insert(out.end(), b.begin() + r.listAt, b.begin() + r.listEnd);
    if (r.listEnd < r.end) {
      for (const auto& c : r.children) write(c);
      out.resize(out.size() + 25);
    }
    put(out, at, out.size(), 8);
  };
  for (const auto& r : t.top) write(r);
  out.resize(out.size() + 25);                                   // the top-level null record
  out.insert(out.end(), b.begin() + t.nullAt + 13, b.end());  // the footer, as it was
  return out;
}

/** The message of the ValoError that checkBinaryFbx throws, with its code; "" when it passes. */
std::string refusal(const Bytes& b, const std::string& code = "FBX_DAMAGED") {
  try {
    checkBinaryFbx(b.data(), b.size(), "m.fbx");
  } catch (const ValoError& e) {
    EXPECT_EQ(e.code(), code) << e.what();
    return e.what();
  }
  return "";
}

#define EXPECT_REFUSED(bytes, text)                                  \
  do {                                                               \
    const std::string m = refusal(bytes);                            \
    EXPECT_NE(m.find(text), std::string::npos) << "message: " << m; \
  } while (0)

/** Writes the bytes to a fresh file for loadAssimpScene. */
std::string writeTemp(const Bytes& b, const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("valo-fbx-check-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const auto path = (dir / name).string();
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
  return path;
}

std::string loadCode(const Bytes& b, const std::string& name) {
  const std::string path = writeTemp(b, name);
  std::string code = "ok";
  try {
    loadAssimpScene(path);
  } catch (const ValoError& e) {
    code = e.code();
  }
  std::filesystem::remove_all(std::filesystem::path(path).parent_path());
  return code;
}

}  // namespace

TEST(FbxCheck, TheDefaultSceneIsWholeAsWrittenAndAs7500) {
  const Bytes b = defaultFbx();
  ASSERT_GT(b.size(), 20000u);
  EXPECT_EQ(sniffFbx(b.data(), b.size(), false), FbxKind::Binary);
  EXPECT_EQ(refusal(b), "");
  const Bytes wide = rewriteAs7500(b);
  EXPECT_EQ(get(wide, 23, 4), 7500u);
  EXPECT_EQ(refusal(wide), "");
  // Assimp reads both, to the same scene.
  EXPECT_EQ(loadCode(b, "default.fbx"), "ok");
  EXPECT_EQ(loadCode(wide, "default-7500.fbx"), "ok");
}

TEST(FbxCheck, AnArrayLengthOfFourBillionIsRefusedBeforeAssimpAllocates) {
  // The fuzz harness's "hang": Assimp resized a buffer to 4 GiB for the Normals array.
  Bytes b = defaultFbx();
  ASSERT_EQ(get(b, 13910, 4), 0x2d0u);  // 720 doubles
  put(b, 13910, 0xffffffff, 4);
  EXPECT_REFUSED(b, "record Normals at byte 13889: the 'd' array at byte 13909 (4294967295 elements)");
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(loadCode(b, "huge-array.fbx"), "FBX_DAMAGED");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 2.0);
}

TEST(FbxCheck, AnArrayClaimingMoreThanItsCompressedBytesCanHoldIsRefused) {
  Bytes b = defaultFbx();
  const Tree t(b);
  const size_t p = t.named("Normals").props[0];
  put(b, p + 1, 0x10000000, 4);  // 2 GiB of doubles
  EXPECT_REFUSED(b, "more than the 1 GiB");
  put(b, p + 1, 0x100000, 4);  // 8 MiB from a few dozen bytes: no deflate stream packs that tight
  EXPECT_REFUSED(b, "which " + std::to_string(get(b, p + 9, 4)) + " compressed bytes cannot hold");
}

TEST(FbxCheck, APropertyListLengthOfAllOnesIn7500IsRefused) {
  // Assimp 5.2 aborted on this (ai_assert begin <= cursor in FBXBinaryTokenizer.cpp).
  Bytes b = rewriteAs7500(defaultFbx());
  const Tree t(b);
  const Record& r = t.named("Vertices");
  put(b, r.at + 16, ~std::uint64_t{0}, 8);
  EXPECT_REFUSED(b, "record Vertices at byte " + std::to_string(r.at) + ": its property list of 18446744073709551615 bytes runs past the record's end");
  EXPECT_EQ(loadCode(b, "proplen.fbx"), "FBX_DAMAGED");
}

TEST(FbxCheck, RecordsMustEndAfterTheirStartAndInsideTheirParent) {
  const Bytes source = defaultFbx();
  const Tree t(source);
  const Record& r = t.named("Vertices");
  const Record& parent = *t.find([&](const Record& x) { return !x.children.empty() && &x.children[0] <= &r && &r <= &x.children.back(); });
  Bytes b = source;
  put(b, r.at, r.at, 4);
  EXPECT_REFUSED(b, "the record at byte " + std::to_string(r.at) + " ends at byte " + std::to_string(r.at) + ", before its start");
  b = source;
  put(b, r.at, r.at + 5, 4);
  EXPECT_REFUSED(b, "the record at byte " + std::to_string(r.at) + " ends at byte " + std::to_string(r.at + 5) + ", inside its own 13-byte header");
  b = source;
  put(b, r.at, parent.end, 4);  // into the parent's null record
  EXPECT_REFUSED(b, "past the end of its parent's nested list at byte " + std::to_string(parent.end - 13));
  b = source;
  put(b, t.top[0].at, b.size() + 1, 4);
  EXPECT_REFUSED(b, "past the end of the file at byte " + std::to_string(b.size()));
}

TEST(FbxCheck, PropertiesMustFillThePropertyListExactly) {
  Bytes b = defaultFbx();
  const Tree t(b);
  const Record& r = *t.find([](const Record& x) { return x.props.size() >= 3 && x.children.empty(); });
  put(b, r.at + 4, r.props.size() - 1, 4);
  EXPECT_REFUSED(b, "properties end at byte " + std::to_string(r.props.back()) + ", not at byte " + std::to_string(r.listEnd));
  put(b, r.at + 4, 0xffffffff, 4);
  EXPECT_REFUSED(b, "4294967295 properties cannot fit");
}

TEST(FbxCheck, UnknownTypeCodesAreRefused) {
  Bytes b = defaultFbx();
  const size_t p = Tree(b).named("Vertices").props[0];
  b[p] = 'X';
  EXPECT_REFUSED(b, "unknown property type code 0x58 at byte " + std::to_string(p));
}

TEST(FbxCheck, AStringRunningPastItsRecordIsRefused) {
  Bytes b = defaultFbx();
  const Tree t(b);
  const Record& r = *t.find([&](const Record& x) { return !x.props.empty() && b[x.props[0]] == 'S'; });
  put(b, r.props[0] + 1, get(b, r.props[0] + 1, 4) + 1000, 4);
  EXPECT_REFUSED(b, "the string at byte " + std::to_string(r.props[0]));
  put(b, r.props[0] + 1, 0xffffffff, 4);
  EXPECT_REFUSED(b, "(4294967295 bytes) runs past");
}

TEST(FbxCheck, ArraysAreStoredPlainOrCompressedAndHoldWhatTheirLengthSays) {
  const Bytes source = defaultFbx();
  const Tree t(source);
  const Record* plain = t.find([&](const Record& x) { return !x.props.empty() && std::string("fdli").find(static_cast<char>(source[x.props[0]])) != std::string::npos && get(source, x.props[0] + 5, 4) == 0; });
  const Record* packed = t.find([&](const Record& x) { return !x.props.empty() && std::string("fdli").find(static_cast<char>(source[x.props[0]])) != std::string::npos && get(source, x.props[0] + 5, 4) == 1; });
  ASSERT_TRUE(plain && packed);
  const size_t p = plain->props[0], q = packed->props[0];

  Bytes b = source;
  put(b, p + 5, 2, 4);
  EXPECT_REFUSED(b, "has encoding 2; arrays are stored plain (0) or zlib-compressed (1)");
  b = source;
  put(b, p + 1, get(b, p + 1, 4) + 1, 4);
  EXPECT_REFUSED(b, "is stored uncompressed in " + std::to_string(get(b, p + 9, 4)) + " bytes");

  b = source;
  put(b, q + 1, get(b, q + 1, 4) + 1, 4);
  EXPECT_REFUSED(b, "inflates to ");
  EXPECT_REFUSED(b, "its length says");
  b = source;
  put(b, q + 1, get(b, q + 1, 4) - 1, 4);
  EXPECT_REFUSED(b, "inflates to more than");
  b = source;
  b[q + 13 + get(b, q + 9, 4) - 1] ^= 0x55;  // the Adler-32 at the stream's end
  EXPECT_REFUSED(b, "its zlib stream is damaged (incorrect data check)");
  b = source;
  b[q + 13] = 0x00;  // the zlib header
  EXPECT_REFUSED(b, "its zlib stream is damaged");
}

TEST(FbxCheck, NullRecordsMustBeWholeAndInPlace) {
  const Bytes source = defaultFbx();
  const Tree t(source);
  const Record& parent = *t.find([](const Record& x) { return !x.children.empty(); });
  Bytes b = source;
  b[parent.end - 2] = 1;
  EXPECT_REFUSED(b, "the null record at byte " + std::to_string(parent.end - 13) + " that ends its nested list is not all zeros");
  b = source;
  b[t.nullAt + 5] = 1;
  EXPECT_REFUSED(b, "the null record at byte " + std::to_string(t.nullAt) + " that closes the top level is not all zeros");
  // Cut right after the last top-level record, or inside its null record.
  b.assign(source.begin(), source.begin() + static_cast<std::ptrdiff_t>(t.nullAt));
  EXPECT_REFUSED(b, "without the null record that closes the top level");
  b.assign(source.begin(), source.begin() + static_cast<std::ptrdiff_t>(t.nullAt + 5));
  EXPECT_REFUSED(b, "without the null record that closes the top level");
}

TEST(FbxCheck, TruncatedFilesAreRefusedWherever) {
  const Bytes source = defaultFbx();
  for (size_t n : {size_t{0}, size_t{20}, size_t{26}, size_t{27}, size_t{40}, size_t{1000}, source.size() / 2, source.size() - 200}) {
    Bytes b(source.begin(), source.begin() + static_cast<std::ptrdiff_t>(n));
    if (n < 18) continue;  // not even the magic: no binary FBX to check
    EXPECT_NE(refusal(b), "") << "cut to " << n << " bytes";
  }
}

TEST(FbxCheck, NestingIsBounded) {
  // A record nested 80 deep, each holding only the next: a valid shape, too deep to trust.
  Bytes b = defaultFbx();
  b.resize(27);
  const int depth = 80;
  std::vector<size_t> starts;
  for (int i = 0; i < depth; ++i) {
    starts.push_back(b.size());
    b.resize(b.size() + 13);
    b[b.size() - 1] = 1;
    b.push_back('N');
  }
  for (int i = depth - 1; i >= 0; --i) {
    b.resize(b.size() + 13);  // the null record ending record i's nested list
    put(b, starts[static_cast<size_t>(i)], b.size(), 4);
  }
  b.resize(b.size() + 13 + 160);  // the top-level null record, and room for a footer
  EXPECT_REFUSED(b, "nests deeper than 64 levels");
}

TEST(FbxCheck, BigEndianFilesAreRefusedAsSuch) {
  Bytes b = defaultFbx();
  b[23] = 0, b[24] = 0, b[25] = 0x1c, b[26] = 0xe8;  // 7400, big-endian
  const std::string m = refusal(b, "FBX_BIG_ENDIAN");
  EXPECT_NE(m.find("big-endian binary FBX 7400"), std::string::npos) << m;
}

TEST(FbxCheck, ModelsParentedInACycleAreRefused) {
  // Assimp's converter recursed for ever (a stack overflow) on a cycle reachable from the root.
  Bytes b = defaultFbx();
  const Tree t(b);
  const auto links = [&](const Record& r) { return r.name == "C" && r.props.size() == 3 && b[r.props[1]] == 'L' && b[r.props[2]] == 'L'; };
  const Record& top = *t.find([&](const Record& r) { return links(r) && get(b, r.props[2] + 1, 8) == 0; });
  const std::uint64_t model = get(b, top.props[1] + 1, 8);
  const Record& under = *t.find([&](const Record& r) { return links(r) && get(b, r.props[2] + 1, 8) == model; });
  put(b, top.props[2] + 1, get(b, under.props[1] + 1, 8), 8);  // the top model now hangs under its own child
  EXPECT_REFUSED(b, "its models' parent links form a cycle (model ");
  EXPECT_EQ(loadCode(b, "cycle.fbx"), "FBX_DAMAGED");
}

TEST(FbxCheck, ABinaryFileSavedAsUtf8TextIsNamedAsSuch) {
  // Every byte above 0x7F read as Latin-1 and written back as UTF-8: two bytes each.
  Bytes mangled;
  for (const std::uint8_t c : defaultFbx()) {
    if (c < 0x80) mangled.push_back(c);
    else mangled.push_back(static_cast<std::uint8_t>(0xc0 | (c >> 6))), mangled.push_back(static_cast<std::uint8_t>(0x80 | (c & 0x3f)));
  }
  const std::string m = refusal(mangled, "FBX_TEXT_MANGLED");
  EXPECT_NE(m.find("this binary FBX file was saved as text"), std::string::npos) << m;
}

TEST(FbxCheck, AssimpGetsTheCheckedBytesWhateverTheFileIsNamed) {
  Bytes b = defaultFbx();
  put(b, 13910, 0xffffffff, 4);
  EXPECT_EQ(loadCode(b, "no-extension"), "FBX_DAMAGED");
  EXPECT_EQ(loadCode(defaultFbx(), "NAMED.FBX"), "ok");
  EXPECT_EQ(loadCode(defaultFbx(), "named.bin"), "ok");
  EXPECT_EQ(sniffFbx(b.data(), 10, false), FbxKind::Other);
}

// ---- ASCII ---------------------------------------------------------------------------------

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/** The default scene as ASCII FBX 7400, written here from its binary records (raw data left out). */
std::string asciiFbx() {
  const Bytes b = defaultFbx();
  const Tree t(b);
  std::string out = "; FBX 7.4.0 project file\n; Written by valo's fbx_check_test\n\n";
  std::function<void(const Record&, const std::string&)> write = [&](const Record& r, const std::string& indent) {
    std::vector<std::string> plain;
    std::string array;
    for (const size_t p : r.props) {
      const char type = static_cast<char>(b[p]);
      switch (type) {
        case 'Y': plain.push_back(std::to_string(static_cast<std::int16_t>(get(b, p + 1, 2)))); break;
        case 'C': plain.push_back(b[p + 1] ? "T" : "F"); break;
        case 'I': plain.push_back(std::to_string(static_cast<std::int32_t>(get(b, p + 1, 4)))); break;
        case 'L': plain.push_back(std::to_string(static_cast<std::int64_t>(get(b, p + 1, 8)))); break;
        case 'F': {
          const auto bits = static_cast<std::uint32_t>(get(b, p + 1, 4));
          float f;
          std::memcpy(&f, &bits, 4);
          plain.push_back(number(f));
          break;
        }
        case 'D': {
          const std::uint64_t bits = get(b, p + 1, 8);
          double d;
          std::memcpy(&d, &bits, 8);
          plain.push_back(number(d));
          break;
        }
        case 'S': {
          std::string s(b.begin() + static_cast<std::ptrdiff_t>(p + 5), b.begin() + static_cast<std::ptrdiff_t>(p + 5 + get(b, p + 1, 4)));
          // Binary "Name\0\1Class" is "Class::Name" in ASCII.
          if (const auto sep = s.find(std::string("\0\1", 2)); sep != std::string::npos) s = s.substr(sep + 2) + "::" + s.substr(0, sep);
          plain.push_back("\"" + s + "\"");
          break;
        }
        case 'R': break;
        default: {
          const size_t n = get(b, p + 1, 4), clen = get(b, p + 9, 4);
          const size_t elem = type == 'd' || type == 'l' ? 8 : type == 'f' || type == 'i' ? 4 : 1;
          Bytes raw(n * elem);
          if (get(b, p + 5, 4) == 1) {
            uLongf len = static_cast<uLongf>(raw.size());
            uncompress(raw.data(), &len, &b[p + 13], static_cast<uLong>(clen));
          } else {
            std::memcpy(raw.data(), &b[p + 13], raw.size());
          }
          array = "*" + std::to_string(n) + " {\n" + indent + "\ta: ";
          for (size_t k = 0; k < n; ++k) {
            if (k) array += ",";
            const std::uint64_t v = get(raw, k * elem, static_cast<int>(elem));
            if (type == 'd') {
              double d;
              std::memcpy(&d, &v, 8);
              array += number(d);
            } else if (type == 'f') {
              float f;
              const auto bits = static_cast<std::uint32_t>(v);
              std::memcpy(&f, &bits, 4);
              array += number(f);
            } else if (type == 'i') {
              array += std::to_string(static_cast<std::int32_t>(v));
            } else {
              array += std::to_string(static_cast<std::int64_t>(v));
            }
          }
          array += "\n" + indent + "}";
        }
      }
    }
    out += indent + r.name + ": ";
    for (size_t k = 0; k < plain.size(); ++k) out += (k ? ", " : "") + plain[k];
    out += array;
    if (!r.children.empty()) {
      out += " {\n";
      for (const auto& c : r.children) write(c, indent + "\t");
      out += indent + "}";
    }
    out += "\n";
  };
  for (const auto& r : t.top) write(r, "");
  return out;
}

std::string asciiRefusal(const std::string& text) {
  try {
    checkAsciiFbx(reinterpret_cast<const std::uint8_t*>(text.data()), text.size(), "m.fbx");
  } catch (const ValoError& e) {
    EXPECT_EQ(e.code(), "FBX_DAMAGED") << e.what();
    return e.what();
  }
  return "";
}

#define EXPECT_ASCII_REFUSED(text, why)                                   \
  do {                                                                    \
    const std::string m = asciiRefusal(text);                             \
    EXPECT_NE(m.find(why), std::string::npos) << "message: " << m;      \
  } while (0)

/** `text` with its first `from` after `after` replaced by `to`. */
std::string replaced(std::string text, const std::string& from, const std::string& to, const std::string& after = "") {
  const size_t start = after.empty() ? 0 : text.find(after);
  const size_t at = text.find(from, start == std::string::npos ? 0 : start);
  if (at == std::string::npos) throw std::runtime_error("no " + from);
  return text.replace(at, from.size(), to);
}

Bytes bytesOf(const std::string& s) { return Bytes(s.begin(), s.end()); }

}  // namespace

TEST(FbxCheckAscii, TheDefaultSceneAsAsciiIsWholeAndAssimpReadsIt) {
  const std::string text = asciiFbx();
  ASSERT_NE(text.find("Normals: *720 {"), std::string::npos);
  const auto* data = reinterpret_cast<const std::uint8_t*>(text.data());
  EXPECT_EQ(sniffFbx(data, text.size(), false), FbxKind::Ascii);
  EXPECT_EQ(asciiRefusal(text), "");
  EXPECT_EQ(loadCode(bytesOf(text), "default-ascii.fbx"), "ok");
  // A text file of another format, named otherwise, is left to Assimp.
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  EXPECT_EQ(sniffFbx(reinterpret_cast<const std::uint8_t*>(obj.data()), obj.size(), false), FbxKind::Other);
  EXPECT_EQ(sniffFbx(reinterpret_cast<const std::uint8_t*>(obj.data()), obj.size(), true), FbxKind::Ascii);
}

TEST(FbxCheckAscii, AnArrayCountMustMatchItsValues) {
  // Assimp reserved 2147483648 vectors (24 GiB) for this before counting the values.
  const std::string text = asciiFbx();
  const std::string big = replaced(text, "Normals: *720", "Normals: *2147483648");
  EXPECT_ASCII_REFUSED(big, "says it holds 2147483648 values ('*2147483648') but holds 720");
  EXPECT_EQ(loadCode(bytesOf(big), "big-count.fbx"), "FBX_DAMAGED");
  EXPECT_ASCII_REFUSED(replaced(text, "Normals: *720", "Normals: *719"), "but holds 720");
  EXPECT_ASCII_REFUSED(replaced(text, "Normals: *720", "Normals: *-1"), "the array count *-1 at line");
  EXPECT_ASCII_REFUSED(replaced(text, "Normals: *720", "Normals: *1e308"), "is not a count");
  EXPECT_ASCII_REFUSED(replaced(text, "Normals: *720", "Normals: *99999999999"), "is not a count");
  EXPECT_ASCII_REFUSED(replaced(text, "a: ", "a: a: ", "Normals: *720"), "but holds 0");
  EXPECT_ASCII_REFUSED(replaced(text, "a: ", "b: ", "Normals: *720"), "holds a node b, where only its values");
  EXPECT_ASCII_REFUSED(replaced(text, " {\n", " \n", "Normals: *720"), "has no values '{ a: ... }'");
}

TEST(FbxCheckAscii, BracesBalanceAndNestAtMost64Deep) {
  const std::string text = asciiFbx();
  const size_t last = text.rfind('}');
  EXPECT_ASCII_REFUSED(std::string(text).erase(last, 1), "the file ends inside the node C of line");
  EXPECT_ASCII_REFUSED(text + "}\n", "closes nothing");
  for (size_t cut : {text.size() / 3, text.size() / 2, text.size() - 3}) EXPECT_NE(asciiRefusal(text.substr(0, cut)), "") << "cut at " << cut;
  std::string deep = "; FBX 7.4.0 project file\n";
  for (int i = 0; i < 80; ++i) deep += "N: {\n";
  for (int i = 0; i < 80; ++i) deep += "}\n";
  EXPECT_ASCII_REFUSED(deep, "nest deeper than 64 levels");
  EXPECT_ASCII_REFUSED("; nothing but a comment\n", "it holds no FBX nodes");
}

TEST(FbxCheckAscii, TokensAreWhatAssimpsTokenizerTakes) {
  const std::string text = asciiFbx();
  EXPECT_ASCII_REFUSED(text + "X: \"never closed\n", "the string that starts at line");
  EXPECT_ASCII_REFUSED(replaced(text, "FBXVersion: 7400", "FBXVersion: \"x\": 7400"), "a ':' at line 6 follows no name");
  EXPECT_ASCII_REFUSED(replaced(text, "FBXVersion: ", "FBXVer\"sion: "), "a '\"' at line 6 starts a string inside the word FBXVer");
  EXPECT_ASCII_REFUSED(replaced(text, "FBXVersion: ", "FBXVersion: 1 "), "two values, 1 and 7400, at line 6 have no ',' between them");
  // Assimp takes a value on the next line without a comma ("some exporters are missing a comma").
  EXPECT_EQ(asciiRefusal("FBXHeaderExtension: 1\n2 {\n}\n"), "");
}

TEST(FbxCheckAscii, WordsThatStartLikeNumbersAreNumbers) {
  const std::string text = asciiFbx();
  for (const char* bad : {"-", ".", "+", "1.2.3", "12abc", "1e", "-.e5", "0x10"}) {
    const std::string m = asciiRefusal(replaced(text, "a: ", std::string("a: ") + bad + ",", "Normals: *720"));
    EXPECT_NE(m.find(std::string("the value ") + bad + " at line"), std::string::npos) << bad << ": " << m;
    EXPECT_NE(m.find("is not a number"), std::string::npos) << bad << ": " << m;
  }
  for (const char* good : {"-1", "+2.5", ".5", "5.", "1e308", "-1E-300", "1.#INF", "-1.#IND", "1.#QNAN", "nan", "-inf", "T", "Y"}) {
    std::string t = text;
    EXPECT_EQ(asciiRefusal(replaced(t, "Version: 1000", std::string("Version: ") + good)), "") << good;
  }
}

TEST(FbxCheckAscii, TheModelHierarchyIsBounded) {
  const std::string text = asciiFbx();
  const auto with = [&](const std::string& models, const std::string& links) {
    return replaced(replaced(text, "Objects:  {\n", "Objects:  {\n" + models), "Connections:  {\n", "Connections:  {\n" + links);
  };
  // A chain 1001 models deep (Assimp and valo's Loader recurse once per level).
  std::string models, links = "\tC: \"OO\", 5000000, 0\n";
  for (int k = 0; k < 1001; ++k) models += "\tModel: " + std::to_string(5000000 + k) + ", \"Model::n\", \"Null\" {\n\t}\n";
  for (int k = 1; k < 1001; ++k) links += "\tC: \"OO\", " + std::to_string(5000000 + k) + ", " + std::to_string(5000000 + k - 1) + "\n";
  EXPECT_ASCII_REFUSED(with(models, links), "its models nest deeper than 1000 levels (model 5001000 is 1001 deep)");
  // 1000 deep is fine.
  const std::string last = "\tC: \"OO\", 5001000, 5000999\n";
  EXPECT_EQ(asciiRefusal(with(models, replaced(links, last, ""))), "");
  // 24 layers of two models, each under both of the layer above: 2^24 nodes once converted.
  models.clear();
  links = "\tC: \"OO\", 6000000, 0\n\tC: \"OO\", 6000001, 0\n";
  for (int k = 0; k < 48; ++k) models += "\tModel: " + std::to_string(6000000 + k) + ", \"Model::n\", \"Null\" {\n\t}\n";
  for (int k = 2; k < 48; ++k)
    for (int p : {k - k % 2 - 2, k - k % 2 - 1}) links += "\tC: \"OO\", " + std::to_string(6000000 + k) + ", " + std::to_string(6000000 + p) + "\n";
  EXPECT_ASCII_REFUSED(with(models, links), "make more than 1000000 nodes");
  // A cycle: a model under its own child.
  EXPECT_ASCII_REFUSED(with("\tModel: 7000000, \"Model::a\", \"Null\" {\n\t}\n\tModel: 7000001, \"Model::b\", \"Null\" {\n\t}\n",
                            "\tC: \"OO\", 7000000, 7000001\n\tC: \"OO\", 7000001, 7000000\n"),
                       "parent links form a cycle (model 700000");
}

TEST(FbxCheckAscii, ABinaryFileWithADamagedMagicIsNamedAsSuch) {
  Bytes b = defaultFbx();
  b[1] = 'A';
  const std::string path = writeTemp(b, "magic.fbx");
  try {
    loadAssimpScene(path);
    ADD_FAILURE() << "loaded";
  } catch (const ValoError& e) {
    EXPECT_EQ(e.code(), "FBX_DAMAGED");
    EXPECT_NE(std::string(e.what()).find("the binary FBX file is damaged: its first bytes are not the \"Kaydara FBX Binary\" header"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(std::filesystem::path(path).parent_path());
}

TEST(FbxCheckAscii, WhatFollowsANulByteIsNeitherReadNorChecked) {
  // Assimp reads the file as a C string: after a NUL there is nothing to check.
  std::string text = asciiFbx();
  text += std::string(1, '\0') + "}}} \"";
  EXPECT_EQ(asciiRefusal(text), "");
}
