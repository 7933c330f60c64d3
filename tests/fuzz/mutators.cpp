#include "mutators.hpp"

#include <cstring>
#include <sstream>
#include <vector>

namespace poise::fuzz {

namespace {

size_t pick(std::minstd_rand& rng, size_t n) { return n == 0 ? 0 : rng() % n; }
template <size_t N>
const char* pickOf(std::minstd_rand& rng, const char* const (&list)[N]) { return list[pick(rng, N)]; }

bool space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}
std::string firstWord(const std::string& line) {
  const auto w = words(line);
  return w.empty() ? "" : w[0];
}
std::string joined(const std::vector<std::string>& w) {
  std::string out;
  for (size_t i = 0; i < w.size(); ++i) out += (i ? " " : "") + w[i];
  return out;
}

const char* const kExtremeNumbers[] = {"0", "-0", "1", "-1", "nan", "-nan", "inf", "-inf", "1e39", "-1e39", "1e300",
                                       "1e-300", "1,5", "x", "-", "+", ".", "1e", "1.#INF", "0x1p3", "99999999999999999999",
                                       "1e99999999999999999999", "0.0001", "1.0000001", "{", "}", ""};

// A BVH file as lines: the hierarchy (through MOTION), the two header values, the motion.
struct Bvh {
  std::vector<std::string> hierarchy, motion;
  std::string frames, frame_time;

  bool parse(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    size_t m = 0;
    while (m < lines.size() && firstWord(lines[m]) != "MOTION") ++m;
    if (m + 2 >= lines.size()) return false;
    const auto f = words(lines[m + 1]), t = words(lines[m + 2]);
    if (f.size() != 2 || f[0] != "Frames:" || t.size() != 3 || t[0] != "Frame") return false;
    hierarchy.assign(lines.begin(), lines.begin() + m + 1);
    frames = f[1];
    frame_time = t[2];
    motion.assign(lines.begin() + m + 3, lines.end());
    while (!motion.empty() && words(motion.back()).empty()) motion.pop_back();
    return true;
  }
  std::string text() const {
    std::string out;
    for (const auto& l : hierarchy) out += l + "\n";
    out += "Frames: " + frames + "\nFrame Time: " + frame_time + "\n";
    for (const auto& l : motion) out += l + "\n";
    return out;
  }

  int channelsOf(size_t line) const {
    const auto w = words(hierarchy[line]);
    if (w.empty() || w[0] != "CHANNELS") return 0;
    return static_cast<int>(w.size()) - 2 > 0 ? static_cast<int>(w.size()) - 2 : 0;
  }
  size_t columnsBefore(size_t line) const {
    size_t n = 0;
    for (size_t i = 0; i < line && i < hierarchy.size(); ++i) n += channelsOf(i);
    return n;
  }
  // The line closing the block that starts at `line` (ROOT, JOINT, End Site), or npos.
  size_t blockEnd(size_t line) const {
    int depth = 0;
    bool opened = false;
    for (size_t i = line; i < hierarchy.size(); ++i) {
      for (char c : hierarchy[i]) {
        if (c == '{') ++depth, opened = true;
        if (c == '}' && --depth == 0 && opened) return i;
      }
    }
    return std::string::npos;
  }
  std::vector<size_t> linesStarting(const char* word) const {
    std::vector<size_t> out;
    for (size_t i = 0; i < hierarchy.size(); ++i)
      if (firstWord(hierarchy[i]) == word) out.push_back(i);
    return out;
  }
  // Every motion line with `count` columns at `at` removed, or `insert` put there.
  void eraseColumns(size_t at, size_t count) {
    for (auto& l : motion) {
      auto w = words(l);
      if (at < w.size()) w.erase(w.begin() + at, w.begin() + std::min(w.size(), at + count));
      l = joined(w);
    }
  }
  void insertColumns(size_t at, const std::vector<std::string>& values) {
    for (auto& l : motion) {
      auto w = words(l);
      w.insert(w.begin() + std::min(at, w.size()), values.begin(), values.end());
      l = joined(w);
    }
  }
};

const char* const kChannelLines[] = {
    "CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation",
    "CHANNELS 3 Xposition Yposition Zposition", "CHANNELS 3 Zrotation Zrotation Yrotation", "CHANNELS 4 Zrotation Xrotation Yrotation",
    "CHANNELS 2 Zrotation Xrotation Yrotation", "CHANNELS 0", "CHANNELS 1000000000 Zrotation", "CHANNELS -3 Zrotation Xrotation Yrotation",
    "CHANNELS 3.0 Zrotation Xrotation Yrotation", "CHANNELS 3 Zrotation Wrotation Yrotation", "CHANNELS 3 zrotation xrotation yrotation",
    "CHANNELS 6 Zrotation Xrotation Yrotation Xposition Yposition Zposition", "CHANNELS 3 Zrotation Xrotation"};

bool mutateBvhOnce(Bvh& b, std::minstd_rand& rng) {
  const bool keep_columns = pick(rng, 10) < 7;  // mostly stay consistent, to reach assimp
  const auto joints = b.linesStarting("JOINT");
  switch (pick(rng, 16)) {
    case 0: {  // drop a joint
      if (joints.empty()) return false;
      const size_t j = joints[pick(rng, joints.size())], end = b.blockEnd(j);
      if (end == std::string::npos) return false;
      const size_t at = b.columnsBefore(j), n = b.columnsBefore(end + 1) - at;
      b.hierarchy.erase(b.hierarchy.begin() + j, b.hierarchy.begin() + end + 1);
      if (keep_columns) b.eraseColumns(at, n);
      return true;
    }
    case 1: {  // duplicate a joint, under the same or a new name
      if (joints.empty()) return false;
      const size_t j = joints[pick(rng, joints.size())], end = b.blockEnd(j);
      if (end == std::string::npos) return false;
      std::vector<std::string> copy(b.hierarchy.begin() + j, b.hierarchy.begin() + end + 1);
      if (pick(rng, 2)) copy[0] += "_copy";
      const size_t at = b.columnsBefore(end + 1), n = at - b.columnsBefore(j);
      std::vector<std::string> values;
      if (!b.motion.empty()) {
        const auto w = words(b.motion[0]);
        for (size_t i = at - n; i < at && i < w.size(); ++i) values.push_back(w[i]);
      }
      b.hierarchy.insert(b.hierarchy.begin() + end + 1, copy.begin(), copy.end());
      if (keep_columns) b.insertColumns(at, values);
      return true;
    }
    case 2: {  // nest a joint one or many levels deeper
      if (joints.empty()) return false;
      const size_t j = joints[pick(rng, joints.size())], end = b.blockEnd(j);
      if (end == std::string::npos) return false;
      const size_t levels = pick(rng, 4) == 0 ? 1 + pick(rng, 200) : 1;
      const size_t at = b.columnsBefore(j);
      b.hierarchy.insert(b.hierarchy.begin() + end + 1, levels, "}");
      for (size_t k = 0; k < levels; ++k) {
        const std::string name = "Wrap" + std::to_string(k);
        b.hierarchy.insert(b.hierarchy.begin() + j, {"JOINT " + name, "{", "OFFSET 0 1 0", "CHANNELS 3 Zrotation Xrotation Yrotation"});
      }
      if (keep_columns) b.insertColumns(at, std::vector<std::string>(3 * levels, "0"));
      return true;
    }
    case 3: {  // lose an OFFSET
      const auto offsets = b.linesStarting("OFFSET");
      if (offsets.empty()) return false;
      b.hierarchy.erase(b.hierarchy.begin() + offsets[pick(rng, offsets.size())]);
      return true;
    }
    case 4: {  // lose a CHANNELS line
      const auto lines = b.linesStarting("CHANNELS");
      if (lines.empty()) return false;
      const size_t c = lines[pick(rng, lines.size())];
      const size_t at = b.columnsBefore(c), n = b.channelsOf(c);
      b.hierarchy.erase(b.hierarchy.begin() + c);
      if (keep_columns) b.eraseColumns(at, n);
      return true;
    }
    case 5: {  // another channel line
      const auto lines = b.linesStarting("CHANNELS");
      if (lines.empty()) return false;
      const size_t c = lines[pick(rng, lines.size())];
      const size_t at = b.columnsBefore(c), was = b.channelsOf(c);
      b.hierarchy[c] = pickOf(rng, kChannelLines);
      const size_t now = b.channelsOf(c);
      if (keep_columns && now < was) b.eraseColumns(at + now, was - now);
      if (keep_columns && now > was) b.insertColumns(at + was, std::vector<std::string>(now - was, "0"));
      return true;
    }
    case 6: {
      static const char* const kFrames[] = {"0", "-1", "1", "2", "1000000", "1000001", "2147483647", "4294967296",
                                            "100000000", "99999999999999999999", "1.5", "0x10", "", "+1", "0001"};
      if (pick(rng, 3) == 0) {
        const long n = static_cast<long>(b.motion.size()) + (pick(rng, 2) ? 1 : -1);
        b.frames = std::to_string(n);
      } else {
        b.frames = pickOf(rng, kFrames);
      }
      return true;
    }
    case 7: {
      static const char* const kTimes[] = {"0", "-0", "-0.0083", "inf", "-inf", "nan", "1e300", "1e-300", "0.0001",
                                           "0.00009999", "1", "1.0000001", "1e39", "", ".0083333", "0.033333", "8.3e-3"};
      b.frame_time = pickOf(rng, kTimes);
      return true;
    }
    case 8: {  // motion lines: drop, repeat or add, with Frames: following or not
      if (b.motion.empty()) return false;
      const size_t i = pick(rng, b.motion.size());
      switch (pick(rng, 4)) {
        case 0: b.motion.erase(b.motion.begin() + i); break;
        case 1: b.motion.insert(b.motion.begin() + i, b.motion[i]); break;
        case 2: b.motion.insert(b.motion.end(), 1 + pick(rng, 50), b.motion[i]); break;
        default: b.motion.insert(b.motion.begin() + i, ""); break;
      }
      if (pick(rng, 2)) b.frames = std::to_string(b.motion.size());
      return true;
    }
    case 9: {  // a value: gone, added, moved to the next line, or replaced by something odd
      if (b.motion.empty()) return false;
      const size_t i = pick(rng, b.motion.size());
      auto w = words(b.motion[i]);
      if (w.empty()) return false;
      const size_t k = pick(rng, w.size());
      switch (pick(rng, 4)) {
        case 0: w.erase(w.begin() + k); break;
        case 1: w.insert(w.begin() + k, "0"); break;
        case 2:
          if (i + 1 < b.motion.size()) {
            b.motion[i + 1] = w.back() + " " + b.motion[i + 1];
            w.pop_back();
          }
          break;
        default: w[k] = pickOf(rng, kExtremeNumbers); break;
      }
      b.motion[i] = joined(w);
      return true;
    }
    case 10: {  // CHANNELS after a joint's children: the dangling write of the file
      if (joints.empty()) return false;
      const size_t j = joints[pick(rng, joints.size())], end = b.blockEnd(j);
      if (end == std::string::npos) return false;
      b.hierarchy.insert(b.hierarchy.begin() + end, pickOf(rng, kChannelLines));
      return true;
    }
    case 11: {  // a number in the hierarchy
      const auto offsets = b.linesStarting("OFFSET");
      if (offsets.empty()) return false;
      const size_t o = offsets[pick(rng, offsets.size())];
      auto w = words(b.hierarchy[o]);
      if (w.size() > 1) w[1 + pick(rng, w.size() - 1)] = pickOf(rng, kExtremeNumbers);
      if (pick(rng, 3) == 0) w.pop_back();
      b.hierarchy[o] = joined(w);
      return true;
    }
    case 12: {  // swap two hierarchy lines
      if (b.hierarchy.size() < 3) return false;
      std::swap(b.hierarchy[1 + pick(rng, b.hierarchy.size() - 2)], b.hierarchy[1 + pick(rng, b.hierarchy.size() - 2)]);
      return true;
    }
    case 13: {  // a brace or keyword line gone, or one more
      if (b.hierarchy.size() < 2) return false;
      static const char* const kLines[] = {"{", "}", "End Site", "JOINT", "ROOT Other", "MOTION", "End", "Site", "HIERARCHY"};
      const size_t i = 1 + pick(rng, b.hierarchy.size() - 1);
      if (pick(rng, 2))
        b.hierarchy.erase(b.hierarchy.begin() + i);
      else
        b.hierarchy.insert(b.hierarchy.begin() + i, pickOf(rng, kLines));
      return true;
    }
    case 14: {  // an End Site more, or a joint in place of one
      const auto sites = b.linesStarting("End");
      if (sites.empty()) return false;
      const size_t s = sites[pick(rng, sites.size())], end = b.blockEnd(s);
      if (end == std::string::npos) return false;
      if (pick(rng, 2)) {
        std::vector<std::string> copy(b.hierarchy.begin() + s, b.hierarchy.begin() + end + 1);
        b.hierarchy.insert(b.hierarchy.begin() + end + 1, copy.begin(), copy.end());
      } else if (end == s + 3) {  // End Site, {, OFFSET, }
        const size_t at = b.columnsBefore(s);
        b.hierarchy[s] = "JOINT Leaf";
        b.hierarchy.insert(b.hierarchy.begin() + s + 3, "CHANNELS 3 Zrotation Xrotation Yrotation");
        if (keep_columns) b.insertColumns(at, {"0", "0", "0"});
      }
      return true;
    }
    default: {  // CRLF, tabs and blank tails, which must not matter
      for (auto& l : b.motion)
        if (pick(rng, 2)) l += "\r";
      if (!b.motion.empty()) b.motion.push_back(pick(rng, 2) ? "\t" : "");
      return true;
    }
  }
}

// Cut at a token boundary: the file ending anywhere a reader might stop.
std::string truncated(const std::string& text, std::minstd_rand& rng) {
  std::vector<size_t> cuts;
  for (size_t i = 1; i < text.size(); ++i)
    if (space(text[i]) && !space(text[i - 1])) cuts.push_back(i);
  if (cuts.empty()) return "";
  return text.substr(0, cuts[pick(rng, cuts.size())]);
}

}  // namespace

std::string mutateBvh(const std::string& text, std::minstd_rand& rng) {
  if (text.find("HIERARCHY") == std::string::npos) return "";
  Bvh b;
  if (pick(rng, 12) == 0 || !b.parse(text)) return truncated(text, rng);
  const size_t n = 1 + (pick(rng, 4) == 0 ? pick(rng, 3) : 0);
  bool changed = false;
  for (size_t i = 0; i < n; ++i) changed = mutateBvhOnce(b, rng) || changed;
  return changed ? b.text() : "";
}

namespace {

// A field of a binary FBX that holds a length, an offset, a count or a type.
struct Field {
  enum Kind { Header, NameLength, Type, StringLength, ArrayCount, ArrayEncoding, ArrayStored };
  size_t at, width;
  Kind kind;
};

// Records of the binary layout, as far as they hold together.
void walkRecords(const std::string& b, size_t at, size_t limit, bool wide, int depth, std::vector<Field>& out) {
  const size_t w = wide ? 8 : 4, header = 3 * w + 1;
  auto word = [&](size_t p) {
    uint64_t v = 0;
    std::memcpy(&v, b.data() + p, w);
    return v;
  };
  while (at + header <= limit && depth < 64) {
    const uint64_t end = word(at), count = word(at + w), length = word(at + 2 * w);
    if (end == 0 || end > limit || end < at + header) return;
    for (size_t k = 0; k < 3; ++k) out.push_back({at + k * w, w, Field::Header});
    out.push_back({at + 3 * w, 1, Field::NameLength});
    size_t p = at + header + static_cast<uint8_t>(b[at + 3 * w]);
    if (p > end || length > end - p) return;
    const size_t props_end = p + length;
    for (uint64_t i = 0; i < count && p < props_end; ++i) {
      const char t = b[p];
      out.push_back({p, 1, Field::Type});
      ++p;
      if (t == 'Y') p += 2;
      else if (t == 'C') p += 1;
      else if (t == 'I' || t == 'F') p += 4;
      else if (t == 'D' || t == 'L') p += 8;
      else if ((t == 'S' || t == 'R') && p + 4 <= props_end) {
        uint32_t n;
        std::memcpy(&n, b.data() + p, 4);
        out.push_back({p, 4, Field::StringLength});
        p += 4 + n;
      } else if (std::strchr("fdlibc", t) && t && p + 12 <= props_end) {
        uint32_t stored;
        std::memcpy(&stored, b.data() + p + 8, 4);
        out.push_back({p, 4, Field::ArrayCount});
        out.push_back({p + 4, 4, Field::ArrayEncoding});
        out.push_back({p + 8, 4, Field::ArrayStored});
        p += 12 + stored;
      } else {
        return;
      }
    }
    if (props_end + header <= end) walkRecords(b, props_end, end - header, wide, depth + 1, out);
    at = end;
  }
}

}  // namespace

std::string mutateFbx(const std::string& bytes, std::minstd_rand& rng) {
  if (bytes.size() < 27 || bytes.compare(0, 18, "Kaydara FBX Binary") != 0) return "";
  std::string b = bytes;
  uint32_t version;
  std::memcpy(&version, b.data() + 23, 4);
  if (pick(rng, 20) == 0) {  // the other word size, or a version from nowhere
    static const uint32_t kVersions[] = {7400, 7500, 7700, 6100, 0, 0xFFFFFFFF};
    const uint32_t v = kVersions[pick(rng, 6)];
    std::memcpy(&b[23], &v, 4);
    return b;
  }
  std::vector<Field> fields;
  walkRecords(b, 27, b.size(), version >= 7500, 0, fields);
  if (fields.empty()) return "";
  const Field f = fields[pick(rng, fields.size())];
  if (f.kind == Field::Type) {
    static const char kTypes[] = "YCIFDLSRfdlibcX\0a";
    b[f.at] = kTypes[pick(rng, sizeof kTypes - 1)];
    return b;
  }
  if (f.kind == Field::NameLength) {
    b[f.at] = static_cast<char>(pick(rng, 3) == 0 ? 255 : b[f.at] + (pick(rng, 2) ? 1 : -1));
    return b;
  }
  if (f.kind == Field::ArrayEncoding) {
    const uint32_t e = static_cast<uint32_t>(pick(rng, 3));
    std::memcpy(&b[f.at], &e, 4);
    return b;
  }
  uint64_t was = 0;
  std::memcpy(&was, b.data() + f.at, f.width);
  const uint64_t candidates[] = {0, 1, 0x7FFFFFFF, 0xFFFFFFFF, 0x80000000, was + 1, was - 1, was * 2, b.size(),
                                 b.size() - f.at, 0xFFFFFFFFFFFFFFFF, 0x7FFFFFFFFFFFFFFF, static_cast<uint64_t>(rng())};
  uint64_t v = candidates[pick(rng, sizeof candidates / sizeof candidates[0])];
  std::memcpy(&b[f.at], &v, f.width);
  // The shape: a huge zlib array.
  if (f.kind == Field::ArrayCount && pick(rng, 4) == 0) {
    const uint32_t one = 1;
    std::memcpy(&b[f.at + 4], &one, 4);
  }
  return b;
}

}  // namespace poise::fuzz
