#include "fbx_guard.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "poise/error.hpp"

namespace poise {

namespace {

[[noreturn]] void refuse(const std::string& where, const std::string& what) {
  throw Error(ErrorCode::ImportFailed, "malformed FBX: " + where + ": " + what);
}

std::string printable(std::string_view t) {
  std::string out;
  for (size_t i = 0; i < t.size() && i < 40; ++i) {
    const unsigned char c = static_cast<unsigned char>(t[i]);
    out += c >= 0x20 && c < 0x7f ? static_cast<char>(c) : '?';
  }
  return t.size() > 40 ? out + "..." : out;
}

std::string mib(uint64_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

// The binary layout (FBX 7.x): a 27-byte header (magic, version u32), then records of
// endOffset, numProperties, propertyListLen (u32 before 7500, u64 from 7500), nameLen u8, the
// name, the properties, and, when endOffset lies beyond them, nested records closed by a
// null record of 13 or 25 zero bytes. A zero endOffset at the top level starts the footer.
class Binary {
 public:
  explicit Binary(const std::string& b) : b_(b) {}

  void run() {
    if (b_.size() < 27) refuse("byte 0", "the file ends inside the 27-byte header");
    if (std::memcmp(b_.data() + 18, "  \0\x1a\0", 5) != 0) refuse("byte 18", "the header is not 'Kaydara FBX Binary  \\0\\x1a\\0'");
    uint32_t version = 0;
    std::memcpy(&version, b_.data() + 23, 4);
    if (version < 2000 || version > 9999)
      refuse("byte 23", "version " + std::to_string(version) + " is not an FBX version (2000 .. 9999)");
    wide_ = version >= 7500;
    word_ = wide_ ? 8 : 4;
    header_ = 3 * word_ + 1;
    uint64_t at = 27;
    while (at < b_.size()) {
      if (b_.size() - at < word_) refuse(where(at), "the file ends inside a record header");
      if (word(at) == 0) break;  // the footer follows
      at = record(at, b_.size(), 1);
    }
    clusters();
  }

 private:
  uint64_t word(uint64_t at) const {
    if (wide_) {
      uint64_t v;
      std::memcpy(&v, b_.data() + at, 8);
      return v;
    }
    uint32_t v;
    std::memcpy(&v, b_.data() + at, 4);
    return v;
  }
  uint32_t u32(uint64_t at) const {
    uint32_t v;
    std::memcpy(&v, b_.data() + at, 4);
    return v;
  }

  std::string where(uint64_t at) const {
    std::string path;
    for (std::string_view n : path_) path += (path.empty() ? "" : "/") + printable(n);
    return "byte " + std::to_string(at) + (path.empty() ? "" : " (" + path + ")");
  }

  // The record at `at`, inside a list ending at `limit`; returns its end.
  uint64_t record(uint64_t at, uint64_t limit, int depth) {
    const std::string parent = depth == 1 ? "the end of the file" : "the end of its parent's list";
    if (limit - at < header_) refuse(where(at), "a record header runs past " + parent);
    const uint64_t end = word(at), count = word(at + word_), length = word(at + 2 * word_);
    const uint8_t name_length = static_cast<uint8_t>(b_[at + 3 * word_]);
    if (end == 0) refuse(where(at), "a null record before the end of a list");
    if (end > limit)
      refuse(where(at), "a record ends at byte " + std::to_string(end) + ", past " + parent + " (byte " + std::to_string(limit) + ")");
    if (end < at + header_ + name_length) refuse(where(at), "a record ends at byte " + std::to_string(end) + ", inside its own header");
    const std::string_view name(b_.data() + at + header_, name_length);
    if (name.find('\0') != std::string_view::npos) refuse(where(at), "a record name holds a NUL byte");
    if (depth > kFbxMaxDepth) refuse(where(at), "records nested more than " + std::to_string(kFbxMaxDepth) + " deep");
    path_.push_back(name);
    const uint64_t props = at + header_ + name_length;
    if (length > end - props)
      refuse(where(at), "the property list (" + std::to_string(length) + " bytes) runs past the record's end (byte " +
                            std::to_string(end) + ")");
    if (count > length)
      refuse(where(at), std::to_string(count) + " properties cannot fit in " + std::to_string(length) + " bytes");
    uint64_t p = props;
    const uint64_t props_end = props + length;
    uint64_t first[3] = {};
    for (uint64_t i = 0; i < count; ++i) {
      if (i < 3) first[i] = p;
      p = property(p, props_end, i + 1 == count);
    }
    if (p != props_end)
      refuse(where(at), "the properties take " + std::to_string(p - props) + " bytes, the header says " + std::to_string(length));
    note(depth, name, first, count);
    if (props_end < end) {
      if (end - props_end < header_)
        refuse(where(props_end), "no room for the null record that closes the nested list");
      const uint64_t stop = end - header_;
      for (uint64_t c = props_end; c < stop;) c = record(c, stop, depth + 1);
      for (uint64_t i = stop; i < end; ++i)
        if (b_[i] != '\0') refuse(where(stop), "the null record closing the nested list is not all zero");
    }
    path_.pop_back();
    return end;
  }

  uint64_t property(uint64_t p, uint64_t limit, bool last) {
    if (p >= limit) refuse(where(p), "more properties than the property list holds");
    const char type = b_[p];
    const uint64_t start = p++;
    auto need = [&](uint64_t n) {
      if (n > limit - p)
        refuse(where(start), "a '" + printable(std::string_view(&type, 1)) + "' property runs past its property list (byte " +
                                 std::to_string(limit) + ")");
      p += n;
    };
    switch (type) {
      case 'Y': need(2); break;
      case 'C': need(1); break;
      case 'I': case 'F': need(4); break;
      case 'D': case 'L': need(8); break;
      case 'S': case 'R': {
        need(4);
        need(u32(p - 4));
        break;
      }
      case 'f': case 'i': case 'd': case 'l': case 'b': case 'c': {
        need(12);
        const uint64_t n = u32(p - 12), encoding = u32(p - 8), stored = u32(p - 4);
        const uint64_t element = type == 'd' || type == 'l' ? 8 : type == 'f' || type == 'i' ? 4 : 1;
        const uint64_t bytes = n * element;
        const std::string what = "a '" + std::string(1, type) + "' array of " + std::to_string(n) + " elements (" +
                                 std::to_string(bytes) + " bytes)";
        // assimp's reader gives a 'b' array the rest of the list, whatever it holds.
        if (type == 'b' && !last) refuse(where(start), "a 'b' array that is not the record's last property");
        if (encoding == 0 && bytes != stored)
          refuse(where(start), what + " stored raw in " + std::to_string(stored) + " bytes");
        if (encoding == 1 && bytes > kFbxMaxZlibRatio * stored)
          refuse(where(start), what + " from " + std::to_string(stored) + " zlib bytes, more than deflate's " +
                                   std::to_string(kFbxMaxZlibRatio) + ":1");
        if (encoding > 1) refuse(where(start), what + " with unknown encoding " + std::to_string(encoding));
        total_ += bytes;
        if (total_ > kFbxMaxArrayBytes)
          refuse(where(start), what + " takes the arrays past " + mib(kFbxMaxArrayBytes) + " in all");
        need(stored);
        break;
      }
      default: {
        static const char* kHex = "0123456789abcdef";
        const unsigned char c = static_cast<unsigned char>(type);
        refuse(where(start), std::string("unknown property type 0x") + kHex[c >> 4] + kHex[c & 15] +
                                 " (known: Y C I F D L S R f d l i b c)");
      }
    }
    return p;
  }

  // Skin clusters, for clusters(): the Geometry and Deformer objects by id, with their
  // Vertices count and Indexes property, and the object-object connections.
  struct Object {
    std::string_view kind, cls;
    uint64_t vertices = 0, indexes = 0;  // Indexes: the property's offset, 0 for none
  };

  char type(uint64_t at) const { return at ? b_[at] : '\0'; }
  int64_t idAt(uint64_t at) const {
    int64_t v;
    std::memcpy(&v, b_.data() + at + 1, 8);
    return v;
  }
  std::string_view stringAt(uint64_t at) const { return std::string_view(b_.data() + at + 5, u32(at + 1)); }

  void note(int depth, std::string_view name, const uint64_t (&first)[3], uint64_t count) {
    if (depth == 2 && path_[0] == "Objects") {
      current_ = nullptr;
      if ((name == "Geometry" || name == "Deformer") && count >= 3 && type(first[0]) == 'L' && type(first[2]) == 'S') {
        current_ = &objects_[idAt(first[0])];
        *current_ = Object{name, stringAt(first[2])};
      }
    } else if (depth == 2 && path_[0] == "Connections" && name == "C" && count >= 3 && type(first[0]) == 'S' &&
               stringAt(first[0]) == "OO" && type(first[1]) == 'L' && type(first[2]) == 'L') {
      parents_.emplace(idAt(first[1]), idAt(first[2]));
    } else if (depth == 3 && current_ && path_[0] == "Objects" && count >= 1) {
      if (current_->kind == "Geometry" && name == "Vertices" && (type(first[0]) == 'd' || type(first[0]) == 'f'))
        current_->vertices = u32(first[0] + 1);
      if (current_->kind == "Deformer" && name == "Indexes" && type(first[0]) == 'i') current_->indexes = first[0];
    }
  }

  // assimp 5.2 asserts (and aborts the process) when a skin cluster names a vertex its
  // geometry does not have, so every Indexes value of a Cluster connected to a Skin connected
  // to a Mesh must be below that mesh's vertex count (Vertices / 3).
  void clusters() const {
    for (const auto& [id, cluster] : objects_) {
      if (cluster.kind != "Deformer" || cluster.cls != "Cluster" || !cluster.indexes) continue;
      for (auto [s, s_end] = parents_.equal_range(id); s != s_end; ++s) {
        const auto skin = objects_.find(s->second);
        if (skin == objects_.end() || skin->second.kind != "Deformer" || skin->second.cls != "Skin") continue;
        for (auto [g, g_end] = parents_.equal_range(s->second); g != g_end; ++g) {
          const auto mesh = objects_.find(g->second);
          if (mesh == objects_.end() || mesh->second.kind != "Geometry" || mesh->second.cls != "Mesh") continue;
          const uint64_t bound = mesh->second.vertices / 3;
          const int64_t worst = largestIndex(cluster.indexes);
          if (worst >= 0 && static_cast<uint64_t>(worst) >= bound)
            refuse("byte " + std::to_string(cluster.indexes) + " (Objects/Deformer/Indexes)",
                   "skin cluster " + std::to_string(id) + " names vertex " + std::to_string(worst) + ", and geometry " +
                       std::to_string(g->second) + " has " + std::to_string(bound));
        }
      }
    }
  }

  // The largest value of an 'i' array (raw or zlib; what a broken stream leaves unwritten
  // assimp reads as 0), or -1 for none.
  int64_t largestIndex(uint64_t at) const {
    const uint32_t n = u32(at + 1), encoding = u32(at + 5), stored = u32(at + 9);
    const unsigned char* data = reinterpret_cast<const unsigned char*>(b_.data()) + at + 13;
    int64_t worst = -1;
    uint64_t seen = 0;
    auto take = [&](const unsigned char* p, size_t bytes) {
      for (size_t k = 0; k + 4 <= bytes && seen < n; k += 4, ++seen) {
        int32_t v;
        std::memcpy(&v, p + k, 4);
        worst = std::max<int64_t>(worst, v);
      }
    };
    if (encoding == 0) {
      take(data, stored);
    } else {
      z_stream z{};
      if (inflateInit(&z) != Z_OK) return worst;
      struct End {  // the stream is ended on every way out of this block
        z_stream& z;
        ~End() { inflateEnd(&z); }
      } end{z};
      z.next_in = const_cast<unsigned char*>(data);
      z.avail_in = stored;
      unsigned char out[1 << 16];
      size_t carry = 0;
      for (int r = Z_OK; r == Z_OK && seen < n;) {
        z.next_out = out + carry;
        z.avail_out = static_cast<uInt>(sizeof out - carry);
        r = inflate(&z, Z_NO_FLUSH);
        const size_t have = sizeof out - z.avail_out;
        if (have == carry) break;
        take(out, have - have % 4);
        carry = have % 4;
        std::memmove(out, out + have - carry, carry);
      }
    }
    return seen < n ? std::max<int64_t>(worst, 0) : worst;
  }

  std::unordered_map<int64_t, Object> objects_;
  std::unordered_multimap<int64_t, int64_t> parents_;  // child id, parent id
  Object* current_ = nullptr;

  const std::string& b_;
  bool wide_ = false;
  uint64_t word_ = 4, header_ = 13;
  uint64_t total_ = 0;
  std::vector<std::string_view> path_;
};

bool base64Char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '+' || c == '/';
}

// The values of a `Content:` key from `i` on (an embedded texture, base64 in quoted strings),
// up to the next key or brace. assimp 5.2 frees the decoded buffer twice when a string's
// decoded size is not the one it computed from the length, and reads before a string's start
// when a value is not quoted; so each must be whole base64: 4n characters, at most two '='
// at the end. Returns where the values end.
size_t content(const std::string& b, size_t i, size_t& line) {
  for (;;) {
    while (i < b.size() && (b[i] == ',' || b[i] == ' ' || b[i] == '\t' || b[i] == '\r' || b[i] == '\n')) line += b[i++] == '\n';
    if (i >= b.size() || b[i] == '{' || b[i] == '}' || b[i] == ';') return i;
    if (b[i] != '"') {
      size_t k = i;
      while (k < b.size() && !std::strchr(" \t\r\n,{}\":;", b[k])) ++k;
      if (k < b.size() && b[k] == ':') return i;  // the next key
      refuse("line " + std::to_string(line), "embedded Content holds '" + printable(std::string_view(b).substr(i, k - i)) +
                                                 "', not a quoted base64 string");
    }
    const size_t open = i++;
    while (i < b.size() && b[i] != '"') line += b[i++] == '\n';
    const std::string_view text(b.data() + open + 1, i - open - 1);
    const std::string where = "line " + std::to_string(line);
    if (text.empty() || text.size() % 4 != 0)
      refuse(where, "embedded Content of " + std::to_string(text.size()) + " characters, not whole base64 (4n characters)");
    const size_t pad = text[text.size() - 1] != '=' ? 0 : text[text.size() - 2] != '=' ? 1 : 2;
    for (size_t k = 0; k + pad < text.size(); ++k)
      if (!base64Char(text[k]))
        refuse(where, "embedded Content has '" + printable(text.substr(k, 1)) + "' at character " + std::to_string(k + 1) +
                          ", not base64 (A-Z a-z 0-9 + /, at most two '=' at the end)");
    if (i < b.size()) ++i;  // the closing quote
  }
}

// ASCII FBX is a brace-nested text that assimp tokenizes whole before parsing: a size cap,
// balanced braces at most kFbxMaxDepth deep (strings and ; comments skipped), `*N` array
// counts no larger than the file could hold (each element takes at least one byte) and
// embedded Content in base64.
void ascii(const std::string& b) {
  if (b.size() > kFbxMaxAsciiBytes)
    refuse("the file", "an ASCII FBX of " + mib(b.size()) + ", more than " + mib(kFbxMaxAsciiBytes));
  int depth = 0;
  size_t line = 1;
  auto at = [&] { return "line " + std::to_string(line); };
  for (size_t i = 0; i < b.size(); ++i) {
    const char c = b[i];
    if (c == '\n') {
      ++line;
    } else if (c == '"') {
      for (++i; i < b.size() && b[i] != '"'; ++i) line += b[i] == '\n';
    } else if (c == ';') {
      while (i + 1 < b.size() && b[i + 1] != '\n') ++i;
    } else if (c == '{') {
      if (++depth > kFbxMaxDepth) refuse(at(), "braces nested more than " + std::to_string(kFbxMaxDepth) + " deep");
    } else if (c == '}') {
      if (--depth < 0) refuse(at(), "a '}' without its '{'");
    } else if (c == 'C' && b.compare(i, 8, "Content:") == 0 && (i == 0 || std::strchr(" \t\r\n{},", b[i - 1]))) {
      i = content(b, i + 8, line) - 1;
    } else if (c == '*' && i + 1 < b.size() && b[i + 1] >= '0' && b[i + 1] <= '9') {
      uint64_t n = 0;
      size_t k = i + 1;
      for (; k < b.size() && b[k] >= '0' && b[k] <= '9'; ++k)
        if (n <= b.size()) n = n * 10 + static_cast<uint64_t>(b[k] - '0');
      if (n > b.size())
        refuse(at(), "'*" + printable(std::string_view(b).substr(i + 1, k - i - 1)) + "' declares more elements than the file has bytes");
      i = k - 1;
    }
  }
  if (depth > 0) refuse(at(), "the file ends inside " + std::to_string(depth) + " open '{'");
}

}  // namespace

void guardFbx(const std::string& bytes) {
  if (bytes.compare(0, 18, "Kaydara FBX Binary") == 0)
    Binary(bytes).run();
  else
    ascii(bytes);
}

}  // namespace poise
