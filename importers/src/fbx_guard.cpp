#include "fbx_guard.hpp"

#include <cstring>
#include <string_view>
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
    for (uint64_t i = 0; i < count; ++i) p = property(p, props_end, i + 1 == count);
    if (p != props_end)
      refuse(where(at), "the properties take " + std::to_string(p - props) + " bytes, the header says " + std::to_string(length));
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
