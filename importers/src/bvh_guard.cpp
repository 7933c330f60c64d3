#include "bvh_guard.hpp"

#include <cfloat>
#include <charconv>
#include <cmath>
#include <string_view>
#include <vector>

#include "poise/error.hpp"

namespace poise {

namespace {

[[noreturn]] void refuse(size_t line, const std::string& what) {
  throw Error(ErrorCode::ImportFailed, "malformed BVH: line " + std::to_string(line) + ": " + what);
}

// assimp's tokenizer splits on C isspace, and the guard must see the tokens it sees.
bool space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }
bool digit(char c) { return c >= '0' && c <= '9'; }

// A token for a message: printable, at most 40 characters, quoted.
std::string quote(std::string_view t) {
  std::string out = "'";
  for (size_t i = 0; i < t.size() && i < 40; ++i) {
    const unsigned char c = static_cast<unsigned char>(t[i]);
    out += c >= 0x20 && c < 0x7f ? static_cast<char>(c) : '?';
  }
  return out + (t.size() > 40 ? "...'" : "'");
}

struct Token {
  std::string_view text;  // empty at the end of the file
  size_t line;
};

std::string found(const Token& t) { return t.text.empty() ? "the end of the file" : quote(t.text); }

// As assimp's GetNextToken: a brace is a token of its own only where a token starts ("a{" is
// one token, "{a" two).
class Tokens {
 public:
  explicit Tokens(std::string_view s) : s_(s) {}
  Token next() {
    while (at_ < s_.size() && space(s_[at_])) {
      if (s_[at_] == '\n') ++line_;
      ++at_;
    }
    const size_t begin = at_;
    if (at_ < s_.size() && (s_[at_] == '{' || s_[at_] == '}')) {
      ++at_;
    } else {
      while (at_ < s_.size() && !space(s_[at_])) ++at_;
    }
    return {s_.substr(begin, at_ - begin), line_};
  }
  size_t offset() const { return at_; }

 private:
  std::string_view s_;
  size_t at_ = 0;
  size_t line_ = 1;
};

enum class Num { Ok, NonFinite, NotNumber, OutOfRange };

// Plain decimals as every exporter writes them, which assimp's fast_atof reads whole (it also
// takes a comma for the point; no exporter writes one). nan and inf spellings, Windows' 1.#INF
// among them, are told apart so that the message can say so.
Num number(std::string_view t, double& out) {
  size_t i = 0;
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
  const std::string_view body = t.substr(i);
  auto starts = [&](const char* w) {
    for (size_t k = 0; w[k]; ++k)
      if (k >= body.size() || (body[k] | 0x20) != w[k]) return false;
    return true;
  };
  if (starts("nan") || starts("inf") || body.find('#') != std::string_view::npos) return Num::NonFinite;
  size_t significant = 0, digits = 0, exp_significant = 0, exp_digits = 0;
  for (; i < t.size() && digit(t[i]); ++i, ++digits)
    if (significant || t[i] != '0') ++significant;
  if (i < t.size() && t[i] == '.')
    for (++i; i < t.size() && digit(t[i]); ++i) ++digits;
  if (digits == 0) return Num::NotNumber;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    if (++i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    for (; i < t.size() && digit(t[i]); ++i, ++exp_digits)
      if (exp_significant || t[i] != '0') ++exp_significant;
    if (exp_digits == 0) return Num::NotNumber;
  }
  if (i != t.size()) return Num::NotNumber;
  // assimp reads the integer part and the exponent as uint64 and gives up on overflow.
  if (significant > 19 || exp_significant > 19) return Num::OutOfRange;
  const char* begin = t.data() + (t[0] == '+' ? 1 : 0);
  const auto r = std::from_chars(begin, t.data() + t.size(), out);
  if (r.ec == std::errc::result_out_of_range) return Num::OutOfRange;
  if (r.ec != std::errc() || r.ptr != t.data() + t.size()) return Num::NotNumber;
  // assimp keeps floats: anything beyond FLT_MAX would become inf.
  return std::isfinite(out) && std::fabs(out) <= FLT_MAX ? Num::Ok : Num::OutOfRange;
}

const char* kChannelNames[] = {"Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};

struct Channel {
  std::string_view joint, name;
};

class Parser {
 public:
  explicit Parser(std::string_view s) : s_(s), tokens_(s) {}

  void run() {
    Token t = tokens_.next();
    if (t.text != "HIERARCHY") refuse(t.line, "expected HIERARCHY at the start, found " + found(t));
    t = tokens_.next();
    if (t.text != "ROOT") refuse(t.line, "expected ROOT after HIERARCHY, found " + found(t));
    joint(t, 1);
    t = tokens_.next();
    if (t.text == "ROOT") refuse(t.line, "a second ROOT: assimp reads one skeleton per file");
    if (t.text != "MOTION") refuse(t.line, "expected MOTION after the hierarchy, found " + found(t));
    motion();
  }

 private:
  void joint(const Token& keyword, int depth) {
    const std::string kw(keyword.text);
    const Token name = tokens_.next();
    if (name.text.empty()) refuse(name.line, "the file ends after " + kw);
    if (name.text == "{" || name.text == "}") refuse(name.line, kw + " without a name");
    const std::string who = "joint " + quote(name.text);
    if (depth > kBvhMaxDepth)
      refuse(keyword.line, who + " is nested " + std::to_string(depth) + " deep, more than " + std::to_string(kBvhMaxDepth));
    if (++joints_ > kBvhMaxJoints) refuse(keyword.line, "more than " + std::to_string(kBvhMaxJoints) + " joints");
    const Token open = tokens_.next();
    if (open.text != "{") refuse(open.line, "expected '{' after " + kw + " " + quote(name.text) + ", found " + found(open));
    Token t = tokens_.next();
    if (t.text != "OFFSET") refuse(t.line, who + " has no OFFSET (it must come first; found " + found(t) + ")");
    offset(who);
    t = tokens_.next();
    if (t.text != "CHANNELS") refuse(t.line, who + " has no CHANNELS after its OFFSET (found " + found(t) + ")");
    channels(name.text, who);
    bool end_site = false;
    for (;;) {
      t = tokens_.next();
      if (t.text == "}") return;
      if (t.text == "JOINT") {
        joint(t, depth + 1);
      } else if (t.text == "End") {
        const Token site = tokens_.next();
        if (site.text != "Site") refuse(site.line, "expected 'End Site', found 'End' followed by " + found(site));
        if (end_site) refuse(t.line, who + " has a second End Site");
        end_site = true;
        if (depth + 1 > kBvhMaxDepth)
          refuse(t.line, "the End Site of " + who + " is nested deeper than " + std::to_string(kBvhMaxDepth));
        const Token o = tokens_.next();
        if (o.text != "{") refuse(o.line, "expected '{' after End Site, found " + found(o));
        const Token off = tokens_.next();
        if (off.text != "OFFSET") refuse(off.line, "the End Site of " + who + " has no OFFSET (found " + found(off) + ")");
        offset("the End Site of " + who);
        const Token c = tokens_.next();
        if (c.text != "}") refuse(c.line, "expected '}' closing the End Site of " + who + " (it holds only an OFFSET), found " + found(c));
      } else if (t.text.empty()) {
        refuse(t.line, "the file ends inside " + who + " (opened on line " + std::to_string(open.line) + ")");
      } else if (t.text == "OFFSET" || t.text == "CHANNELS") {
        // assimp would write these through a reference its children's reads left dangling.
        refuse(t.line, "a second " + std::string(t.text) + " in " + who + ", after its children (one each, before them)");
      } else {
        refuse(t.line, "unexpected " + quote(t.text) + " in " + who + " (expected JOINT, End Site or '}')");
      }
    }
  }

  void offset(const std::string& who) {
    for (int k = 0; k < 3; ++k) {
      const Token t = tokens_.next();
      double v;
      const Num n = number(t.text, v);
      if (n == Num::NonFinite) refuse(t.line, "the OFFSET of " + who + " is non-finite: " + quote(t.text));
      if (n == Num::OutOfRange) refuse(t.line, "the OFFSET of " + who + " is out of range: " + quote(t.text));
      if (n != Num::Ok) refuse(t.line, "the OFFSET of " + who + " needs three numbers, found " + found(t));
    }
  }

  void channels(std::string_view joint, const std::string& who) {
    const Token count = tokens_.next();
    if (count.text != "3" && count.text != "6")
      refuse(count.line, "CHANNELS " + (count.text.empty() ? std::string("and the end of the file") : quote(count.text)) +
                             " in " + who + ": a joint has 3 channels (rotations) or 6 (positions and rotations)");
    const int n = count.text == "3" ? 3 : 6;
    bool seen[6] = {};
    for (int k = 0; k < n; ++k) {
      const Token t = tokens_.next();
      int c = 0;
      while (c < 6 && t.text != kChannelNames[c]) ++c;
      if (c == 6) refuse(t.line, "unknown channel " + found(t) + " in " + who + " (Xposition .. Zrotation)");
      if (seen[c]) refuse(t.line, "channel " + quote(t.text) + " twice in " + who);
      if (n == 3 && c < 3)
        refuse(t.line, who + " has 3 channels and " + quote(t.text) + " among them: 3 channels are the three rotations "
                       "(assimp reads positions only from 6)");
      seen[c] = true;
      channels_.push_back({joint, kChannelNames[c]});
    }
  }

  void motion() {
    const Token f = tokens_.next();
    if (f.text != "Frames:") refuse(f.line, "expected 'Frames:' after MOTION, found " + found(f));
    const Token n = tokens_.next();
    if (n.text.empty()) refuse(n.line, "the file ends after Frames:");
    bool whole = true;
    for (char c : n.text) whole = whole && digit(c);
    if (!whole) refuse(n.line, "Frames: " + quote(n.text) + " is not a whole number of frames");
    const size_t first = std::min(n.text.find_first_not_of('0'), n.text.size());
    long frames = 0;
    if (n.text.size() - first > 7) frames = kBvhMaxFrames + 1;
    for (size_t i = first; i < n.text.size() && frames <= kBvhMaxFrames; ++i) frames = frames * 10 + (n.text[i] - '0');
    if (frames > kBvhMaxFrames)
      refuse(n.line, "Frames: " + quote(n.text) + " is more than the " + std::to_string(kBvhMaxFrames) + " frames a clip may have");
    if (frames == 0) refuse(n.line, "Frames: 0 (a clip needs at least one frame)");
    const Token t1 = tokens_.next(), t2 = tokens_.next();
    if (t1.text != "Frame" || t2.text != "Time:")
      refuse(t1.line, "expected 'Frame Time:' after the frame count, found " + found(t1));
    const Token dt = tokens_.next();
    double v = 0.0;
    const Num kind = number(dt.text, v);
    if (kind == Num::NotNumber) refuse(dt.line, "Frame Time " + found(dt) + " is not a number");
    if (kind != Num::Ok || !(v >= kBvhMinFrameTime && v <= kBvhMaxFrameTime))
      refuse(dt.line, "Frame Time " + quote(dt.text) + " is outside 0.0001 .. 1 s (10 kHz .. 1 Hz)");
    data(dt.line, static_cast<size_t>(frames), n.line);
  }

  // After the Frame Time value: exactly `frames` lines of one number per channel, then only
  // whitespace. assimp reads the values as a token stream, so the line rule is ours; it keeps
  // a value count that happens to match from hiding lines that do not.
  void data(size_t line, size_t frames, size_t frames_line) {
    size_t at = tokens_.offset();
    auto skipBlanks = [&] {
      while (at < s_.size() && s_[at] != '\n' && space(s_[at])) ++at;
    };
    auto token = [&] {
      const size_t b = at;
      while (at < s_.size() && !space(s_[at])) ++at;
      return s_.substr(b, at - b);
    };
    auto restIsBlank = [&](size_t from) {
      for (size_t i = from; i < s_.size(); ++i)
        if (!space(s_[i])) return false;
      return true;
    };
    const std::string declared = std::to_string(frames) + " frames of Frames: (line " + std::to_string(frames_line) + ")";
    skipBlanks();
    if (at < s_.size() && s_[at] != '\n')
      refuse(line, "unexpected " + quote(token()) + " after the Frame Time value (each frame is a line of its own)");
    const size_t width = channels_.size();
    for (size_t frame = 1; frame <= frames; ++frame) {
      if (at >= s_.size() || restIsBlank(at))
        refuse(line, "the motion data ends after " + std::to_string(frame - 1) + " of the " + declared);
      ++at;  // the '\n'
      ++line;
      size_t count = 0;
      for (skipBlanks(); at < s_.size() && s_[at] != '\n'; skipBlanks()) {
        const std::string_view t = token();
        if (count == width)
          refuse(line, "frame " + std::to_string(frame) + " has more values than the " + std::to_string(width) +
                           " channels of the hierarchy");
        double v;
        const Num n = number(t, v);
        const Channel& c = channels_[count++];
        if (n == Num::Ok) continue;
        const std::string what = "frame " + std::to_string(frame) + ", value " + std::to_string(count) + " (" +
                                 std::string(c.joint) + " " + std::string(c.name) + ") is ";
        refuse(line, what + (n == Num::NonFinite ? "non-finite" : n == Num::OutOfRange ? "out of range" : "not a number") +
                         ": " + quote(t));
      }
      if (count == 0) refuse(line, "a blank line in the motion data (frame " + std::to_string(frame) + " of " + std::to_string(frames) + ")");
      if (count < width)
        refuse(line, "frame " + std::to_string(frame) + " has " + std::to_string(count) + " values, the hierarchy " +
                         std::to_string(width) + " channels");
    }
    for (; at < s_.size(); ++at) {
      if (s_[at] == '\n') ++line;
      if (!space(s_[at])) refuse(line, "more motion data than the " + declared);
    }
  }

  std::string_view s_;
  Tokens tokens_;
  std::vector<Channel> channels_;
  int joints_ = 0;
};

}  // namespace

void guardBvh(const std::string& bytes) { Parser(bytes).run(); }

}  // namespace poise
