#!/usr/bin/env python3
"""Writes the hostile-input corpus tests/data/hostile/: small BVH texts and hand-made FBX
binaries, each broken in one way, and expected.txt, the manifest HostileCorpus replays
(file, format hint, ErrorCode, a fragment of the message). Run from anywhere:
`python3 tools/fuzz/make_hostile.py`. The files are generated, not edited by hand; the
fuzzer's findings are added here too, minimized by hand into cases of our own ("Found by
tools/fuzz.sh")."""
import os
import struct
import zlib

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
OUT = os.path.join(ROOT, "tests", "data", "hostile")

cases = []  # (file name, bytes, hint, code, fragment)


def case(name, data, hint, fragment, code="ImportFailed"):
    if isinstance(data, str):
        data = data.encode("latin-1")
    cases.append((name, data, hint, code, fragment))


# --- BVH ------------------------------------------------------------------------------------
# Hips (6 channels) > Spine > Head > End Site, and Hips > LeftLeg > End Site: 15 channels.

def bvh(offset_spine="OFFSET 0 10 0", channels_spine="CHANNELS 3 Zrotation Xrotation Yrotation",
        end_offset="OFFSET 0 5 0", frames=None, frame_time="0.0083333", lines=None, extra=""):
    if lines is None:
        lines = ["0 90 0 0 0 0 1 2 3 4 5 6 7 8 9", "0.5 90 0 1 0 0 1 2 3 4 5 6 7 8 9"]
    if frames is None:
        frames = str(len(lines))
    spine = "\n".join(x for x in (offset_spine, channels_spine) if x)
    return ("HIERARCHY\nROOT Hips\n{\n"
            "OFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
            "JOINT Spine\n{\n" + spine + "\n"
            "JOINT Head\n{\nOFFSET 0 8 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n"
            "End Site\n{\n" + end_offset + "\n}\n}\n}\n"
            "JOINT LeftLeg\n{\nOFFSET 4 -10 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n"
            "End Site\n{\nOFFSET 0 -40 0\n}\n}\n" + extra + "}\n"
            "MOTION\nFrames: " + frames + "\nFrame Time: " + frame_time + "\n" + "\n".join(lines) + "\n")


GOOD = ["0 90 0 0 0 0 1 2 3 4 5 6 7 8 9", "0.5 90 0 1 0 0 1 2 3 4 5 6 7 8 9"]
# The controls: what every BVH case below breaks in one place. They import ("OK").
case("bvh_control.bvh", bvh(), "bvh", "-", "OK")
case("bvh_control_crlf_tabs.bvh", bvh().replace("\n", " \t\r\n").replace(" 0.5 ", "\t0.5\t") + "\r\n\r\n  \n", "bvh", "-", "OK")

# The crasher, 172 bytes: a ROOT and five nested JOINTs without OFFSET, an End Site,
# the file ending after a CHANNELS line that belongs to the ROOT. assimp 5.2 writes those
# channels through a dangling reference: signal 11 (std::bad_alloc with fewer levels).
crasher = ("HIERARCHY\nROOT Hips0\n{\n" + "".join("JOINT j%d\n{\n" % i for i in range(5)) + "End Site\n{\n}\n" +
           "}\n" * 5 + "CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n")
assert len(crasher) == 172
case("bvh_crash_172_bytes.bvh", crasher, "bvh", "joint 'Hips0' has no OFFSET")
# The same bytes under an extension no reader claims: assimp picks its reader by signature.
case("bvh_crash_172_bytes.txt", crasher, "txt", "joint 'Hips0' has no OFFSET")
# The dangling write itself, with every OFFSET and CHANNELS in place before it.
case("bvh_channels_after_children.bvh",
     bvh(extra="CHANNELS 3 Zrotation Xrotation Yrotation\n"), "bvh", "a second CHANNELS in joint 'Hips', after its children")
case("bvh_offset_after_children.bvh", bvh(extra="OFFSET 1 2 3\n"), "bvh", "a second OFFSET in joint 'Hips'")

for name, t in [("zero", "0"), ("negative", "-0.0083"), ("inf", "inf"), ("nan", "nan"), ("huge", "1e300"),
                ("tiny", "0.00001"), ("two_seconds", "2")]:
    case("bvh_frame_time_%s.bvh" % name, bvh(frame_time=t), "bvh", "Frame Time '%s' is outside 0.0001 .. 1 s" % t)
case("bvh_frame_time_text.bvh", bvh(frame_time="fast"), "bvh", "Frame Time 'fast' is not a number")
case("bvh_frames_negative.bvh", bvh(frames="-1"), "bvh", "Frames: '-1' is not a whole number of frames")
case("bvh_frames_fraction.bvh", bvh(frames="1.5"), "bvh", "Frames: '1.5' is not a whole number of frames")
case("bvh_frames_zero.bvh", bvh(frames="0"), "bvh", "Frames: 0 (a clip needs at least one frame)")
case("bvh_frames_huge.bvh", bvh(frames="100000000"), "bvh", "is more than the 1000000 frames a clip may have")
case("bvh_frames_just_above_cap.bvh", bvh(frames="1000001"), "bvh", "is more than the 1000000 frames")
case("bvh_frames_more_than_lines.bvh", bvh(frames="5"), "bvh", "the motion data ends after 2 of the 5 frames")
case("bvh_frames_fewer_than_lines.bvh", bvh(frames="1"), "bvh", "line 34: more motion data than the 1 frames of Frames: (line 31)")
case("bvh_line_short.bvh", bvh(lines=[GOOD[0], "0.5 90 0 1 0 0 1 2 3 4 5 6 7 8"]), "bvh",
     "line 34: frame 2 has 14 values, the hierarchy 15 channels")
case("bvh_line_long.bvh", bvh(lines=[GOOD[0] + " 10", GOOD[1]]), "bvh", "frame 1 has more values than the 15 channels")
# The right number of values in all, split over the wrong lines.
case("bvh_values_across_lines.bvh", bvh(lines=[GOOD[0] + " 0.5 90", GOOD[1][7:]]), "bvh",
     "frame 1 has more values than the 15 channels")
case("bvh_blank_line_in_data.bvh", bvh(lines=[GOOD[0], "", GOOD[1]], frames="2"), "bvh",
     "a blank line in the motion data (frame 2 of 2)")
case("bvh_data_on_frame_time_line.bvh", bvh(frame_time="0.0083333 " + GOOD[0], lines=[GOOD[1]], frames="2"), "bvh",
     "after the Frame Time value")
case("bvh_value_text.bvh", bvh(lines=[GOOD[0], "0.5 90 0 1 0 0 1 2 3 4 5 six 7 8 9"]), "bvh",
     "frame 2, value 12 (Head Yrotation) is not a number: 'six'")
case("bvh_value_comma.bvh", bvh(lines=[GOOD[0], "0,5 90 0 1 0 0 1 2 3 4 5 6 7 8 9"]), "bvh",
     "frame 2, value 1 (Hips Xposition) is not a number: '0,5'")
case("bvh_value_nan.bvh", bvh(lines=[GOOD[0], "0.5 90 0 1 0 0 1 nan 3 4 5 6 7 8 9"]), "bvh",
     "frame 2, value 8 (Spine Xrotation) is non-finite: 'nan'")
case("bvh_value_inf.bvh", bvh(lines=["0 90 0 0 0 -inf 1 2 3 4 5 6 7 8 9", GOOD[1]]), "bvh",
     "frame 1, value 6 (Hips Yrotation) is non-finite: '-inf'")
case("bvh_value_windows_inf.bvh", bvh(lines=[GOOD[0], "0.5 90 0 1 0 0 1 2 3 4 5 6 7 8 1.#INF"]), "bvh",
     "value 15 (LeftLeg Yrotation) is non-finite: '1.#INF'")
case("bvh_value_beyond_float.bvh", bvh(lines=[GOOD[0], "0.5 90 0 1 0 0 1 2 3 4 5 6 7 8 1e39"]), "bvh",
     "value 15 (LeftLeg Yrotation) is out of range: '1e39'")
case("bvh_joint_without_offset.bvh", bvh(offset_spine=""), "bvh", "line 8: joint 'Spine' has no OFFSET")
case("bvh_joint_without_channels.bvh", bvh(channels_spine=""), "bvh", "joint 'Spine' has no CHANNELS after its OFFSET")
case("bvh_end_site_without_offset.bvh", bvh(end_offset=""), "bvh", "the End Site of joint 'Head' has no OFFSET")
case("bvh_end_site_with_channels.bvh", bvh(end_offset="OFFSET 0 5 0\nCHANNELS 3 Zrotation Xrotation Yrotation"),
     "bvh", "expected '}' closing the End Site of joint 'Head'")
case("bvh_offset_two_numbers.bvh", bvh(offset_spine="OFFSET 0 10"), "bvh",
     "the OFFSET of joint 'Spine' needs three numbers, found 'CHANNELS'")
case("bvh_offset_nan.bvh", bvh(offset_spine="OFFSET 0 nan 0"), "bvh", "the OFFSET of joint 'Spine' is non-finite")
for n in ("0", "1", "4", "7", "-3", "3.0", "1000000000"):
    case("bvh_channels_count_%s.bvh" % n.replace("-", "minus").replace(".", "_"),
         bvh(channels_spine="CHANNELS %s Zrotation Xrotation Yrotation" % n), "bvh",
         "CHANNELS '%s' in joint 'Spine': a joint has 3 channels (rotations) or 6" % n)
case("bvh_channels_unknown_name.bvh", bvh(channels_spine="CHANNELS 3 Zrotation Wrotation Yrotation"), "bvh",
     "unknown channel 'Wrotation' in joint 'Spine' (Xposition .. Zrotation)")
case("bvh_channels_lower_case.bvh", bvh(channels_spine="CHANNELS 3 zrotation xrotation yrotation"), "bvh",
     "unknown channel 'zrotation'")
case("bvh_channels_twice.bvh", bvh(channels_spine="CHANNELS 3 Zrotation Zrotation Yrotation"), "bvh",
     "channel 'Zrotation' twice in joint 'Spine'")
case("bvh_channels_3_positions.bvh", bvh(channels_spine="CHANNELS 3 Xposition Yposition Zposition"), "bvh",
     "3 channels are the three rotations")
case("bvh_channels_ends_early.bvh", bvh(channels_spine="CHANNELS 3 Zrotation Xrotation"), "bvh",
     "unknown channel 'JOINT' in joint 'Spine'")
deep = "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n"
for i in range(200):
    deep += "JOINT j%d\n{\nOFFSET 0 1 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n" % i
case("bvh_nested_200_deep.bvh", deep + "}\n" * 201 + "MOTION\nFrames: 1\nFrame Time: 0.01\n" + " ".join(["0"] * 603) + "\n",
     "bvh", "joint 'j127' is nested 129 deep, more than 128")
full = bvh()
case("bvh_ends_inside_hierarchy.bvh", full[:full.index("JOINT LeftLeg")], "bvh", "the file ends inside joint 'Hips' (opened on line 3)")
case("bvh_ends_after_hierarchy.bvh", full[:full.index("MOTION")], "bvh", "expected MOTION after the hierarchy, found the end of the file")
case("bvh_ends_after_frames.bvh", full[:full.index("Frame Time")], "bvh", "expected 'Frame Time:' after the frame count, found the end of the file")
case("bvh_ends_after_joint.bvh", "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\nJOINT", "bvh",
     "the file ends after JOINT")
case("bvh_no_hierarchy.bvh", "HIERACHY\n" + full[len("HIERARCHY\n"):], "bvh", "line 1: expected HIERARCHY at the start, found 'HIERACHY'")
case("bvh_two_roots.bvh", full.replace("MOTION", "ROOT Other\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n}\nMOTION"),
     "bvh", "a second ROOT: assimp reads one skeleton per file")
case("bvh_unknown_keyword.bvh", bvh(extra="Joint Arm\n{\n}\n"), "bvh", "unexpected 'Joint' in joint 'Hips' (expected JOINT, End Site or '}')")
case("bvh_end_without_site.bvh", bvh(extra="End\n{\nOFFSET 0 0 0\n}\n"), "bvh", "expected 'End Site', found 'End' followed by '{'")
case("bvh_two_end_sites.bvh", bvh(extra="End Site\n{\nOFFSET 0 0 0\n}\nEnd Site\n{\nOFFSET 0 0 0\n}\n"), "bvh",
     "joint 'Hips' has a second End Site")
case("bvh_nameless_joint.bvh", bvh(extra="JOINT {\nOFFSET 0 0 0\n}\n"), "bvh", "JOINT without a name")
case("bvh_random_bytes.bvh", bytes(range(256)) * 4, "bvh", "expected HIERARCHY at the start")

# --- FBX binary -----------------------------------------------------------------------------


class Rec:
    """A node record: name, properties [(type code, payload bytes)], children or None."""

    def __init__(self, name, props=(), children=None):
        self.name, self.props, self.children = name.encode("latin-1"), list(props), children
        self.at = 0            # where encode() put it
        self.prop_at = []      # where each property's type code landed


def I(v): return (b"I", struct.pack("<i", v))
def L(v): return (b"L", struct.pack("<q", v))
def D(v): return (b"D", struct.pack("<d", v))
def S(v): v = v.encode("latin-1"); return (b"S", struct.pack("<I", len(v)) + v)


def array(code, values=None, raw=None, count=None, encoding=None):
    """An array property; `raw` is the stored payload (then `count` and `encoding` say what it claims)."""
    fmt = {"f": "f", "d": "d", "i": "i", "l": "q", "b": "B", "c": "B"}[code]
    if raw is None:
        raw = struct.pack("<%d%s" % (len(values), fmt), *values)
        count = len(values)
        if encoding == 1:
            raw = zlib.compress(raw)
    return (code.encode(), struct.pack("<III", count, encoding or 0, len(raw)) + raw)


def encode(recs, at, wide):
    out = b""
    for r in recs:
        r.at = at + len(out)
        body = b""
        r.prop_at = []
        head = 3 * (8 if wide else 4) + 1 + len(r.name)
        for code, payload in r.props:
            r.prop_at.append(r.at + head + len(body))
            body += code + payload
        kids = b""
        if r.children is not None:
            kids = encode(r.children, r.at + head + len(body), wide) + b"\0" * (25 if wide else 13)
        end = r.at + head + len(body) + len(kids)
        w = "<QQQB" if wide else "<IIIB"
        out += struct.pack(w, end, len(r.props), len(body), len(r.name)) + r.name + body + kids
    return out


def fbx(recs, version=7400):
    wide = version >= 7500
    head = b"Kaydara FBX Binary  \0\x1a\0" + struct.pack("<I", version)
    return bytearray(head + encode(recs, len(head), wide) + b"\0" * (25 if wide else 13) + b"\0" * 16)


def scene(vertices_prop=None, extra_props=(), extra_objects=()):
    """A cube-less mesh under one model: enough for assimp to parse the geometry's arrays."""
    verts = vertices_prop or array("d", [0, 0, 0, 1, 0, 0, 0, 1, 0])
    geometry = Rec("Geometry", [L(100), S("Geometry::Tri\0\x01Geometry"), S("Mesh")], [
        Rec("Vertices", [verts]),
        Rec("PolygonVertexIndex", [array("i", [0, 1, -3])] + list(extra_props)),
        Rec("GeometryVersion", [I(124)]),
    ])
    model = Rec("Model", [L(200), S("Model::Tri\0\x01Model"), S("Mesh")], [Rec("Version", [I(232)])])
    return [
        Rec("FBXHeaderExtension", [], [Rec("FBXHeaderVersion", [I(1003)]), Rec("FBXVersion", [I(7400)])]),
        Rec("Objects", [], [geometry, model] + list(extra_objects)),
        Rec("Connections", [], [Rec("C", [S("OO"), L(200), L(0)]), Rec("C", [S("OO"), L(100), L(200)])]),
    ], geometry, model


def patch(data, at, fmt, value):
    data[at:at + struct.calcsize(fmt)] = struct.pack(fmt, value)
    return bytes(data)


recs, geo, model = scene()
base = fbx(recs)
# The control: every guard check passes and assimp reads one triangle.
good_fbx = bytes(base)
case("fbx_control.fbx", good_fbx, "fbx", "-", "OK")
case("fbx7500_control.fbx", bytes(fbx(scene()[0], 7500)), "fbx", "-", "OK")

# The case: a zlib array whose element count is 0x7FFFFFFF (assimp 5.2 allocated and
# zero-filled 4 GB for it as a 32-bit product, then read 8 GB of ints from it).
recs, geo, model = scene()
geo.children[1].props[0] = array("i", raw=zlib.compress(b"\0" * 12), count=0x7FFFFFFF, encoding=1)
case("fbx_zlib_array_0x7fffffff.fbx", bytes(fbx(recs)), "fbx", "a 'i' array of 2147483647 elements (8589934588 bytes) from")
recs, geo, model = scene()
geo.children[1].props[0] = array("i", raw=zlib.compress(b"\0" * 12), count=20000, encoding=1)
case("fbx_zlib_ratio.fbx", bytes(fbx(recs)), "fbx", "more than deflate's 1032:1")
recs, geo, model = scene()
geo.children[1].props[0] = array("i", raw=b"", count=0x7FFFFFFF, encoding=1)
case("fbx_zlib_array_empty.fbx", bytes(fbx(recs)), "fbx", "from 0 zlib bytes")
# A raw array whose byte size wraps to 8 in 32 bits: assimp's tokenizer check passes (its
# parser then refuses the read size).
recs, geo, model = scene()
geo.children[0].props[0] = array("d", raw=b"\0" * 8, count=0x20000001, encoding=0)
case("fbx_raw_array_wraps_32_bits.fbx", bytes(fbx(recs)), "fbx", "a 'd' array of 536870913 elements (4294967304 bytes) stored raw in 8 bytes")
recs, geo, model = scene()
geo.children[0].props[0] = array("d", raw=b"\0" * 20, count=3, encoding=0)
case("fbx_raw_array_wrong_size.fbx", bytes(fbx(recs)), "fbx", "a 'd' array of 3 elements (24 bytes) stored raw in 20 bytes")
recs, geo, model = scene()
geo.children[0].props[0] = array("d", raw=b"\0" * 24, count=3, encoding=2)
case("fbx_array_unknown_encoding.fbx", bytes(fbx(recs)), "fbx", "with unknown encoding 2")
recs, geo, model = scene()
data = fbx(recs)
at = geo.children[0].prop_at[0]
case("fbx_array_length_0xffffffff.fbx", patch(data, at + 1, "<I", 0xFFFFFFFF), "fbx", "a 'd' array of 4294967295 elements")
data = fbx(recs)
case("fbx_array_stored_length_past_list.fbx", patch(data, at + 9, "<I", 0x7FFFFFFF), "fbx", "stored raw in 2147483647 bytes")
data = fbx(recs)
patch(data, at + 1, "<I", 0x00FFFFFF)
case("fbx_array_stored_length_matches_but_past_list.fbx", patch(data, at + 9, "<I", 0x07FFFFF8), "fbx",
     "a 'd' property runs past its property list")
data = fbx(recs)
case("fbx_unknown_property_type.fbx", patch(data, at, "<B", ord("X")), "fbx", "unknown property type 0x58")
data = fbx(recs)
case("fbx_property_type_nul.fbx", patch(data, at, "<B", 0), "fbx", "unknown property type 0x00")

# Record header fields set to the fuzzer's favourite values.
recs, geo, model = scene()
vert = geo.children[0]
data = fbx(recs)
case("fbx_end_offset_0xffffffff.fbx", patch(data, vert.at, "<I", 0xFFFFFFFF), "fbx",
     "a record ends at byte 4294967295, past the end of its parent's list")
data = fbx(recs)
case("fbx_end_offset_zero_nested.fbx", patch(data, vert.at, "<I", 0), "fbx", "a null record before the end of a list")
data = fbx(recs)
end = struct.unpack_from("<I", data, vert.at)[0]
case("fbx_end_offset_plus_one.fbx", patch(data, vert.at, "<I", end + 1), "fbx", "Objects/Geometry/Vertices")
data = fbx(recs)
case("fbx_end_offset_minus_one.fbx", patch(data, vert.at, "<I", end - 1), "fbx", "runs past the record's end")
data = fbx(recs)
case("fbx_end_offset_inside_header.fbx", patch(data, vert.at, "<I", vert.at + 5), "fbx", "inside its own header")
data = fbx(recs)
case("fbx_top_end_offset_past_file.fbx", patch(data, recs[1].at, "<I", len(data) + 1), "fbx",
     "past the end of the file")
data = fbx(recs)
case("fbx_num_properties_0xffffffff.fbx", patch(data, vert.at + 4, "<I", 0xFFFFFFFF), "fbx",
     "4294967295 properties cannot fit in")
data = fbx(recs)
case("fbx_num_properties_plus_one.fbx", patch(data, vert.at + 4, "<I", 2), "fbx", "more properties than the property list holds")
data = fbx(recs)
case("fbx_num_properties_zero.fbx", patch(data, vert.at + 4, "<I", 0), "fbx", "the properties take 0 bytes, the header says")
data = fbx(recs)
case("fbx_property_list_0x7fffffff.fbx", patch(data, vert.at + 8, "<I", 0x7FFFFFFF), "fbx",
     "the property list (2147483647 bytes) runs past the record's end")
data = fbx(recs)
case("fbx_name_length_255.fbx", patch(data, vert.at + 12, "<B", 255), "fbx", "Objects/Geometry")
recs, geo, model = scene(extra_props=[S("x")])
data = fbx(recs)
case("fbx_string_length_0xffffffff.fbx", patch(data, geo.children[1].prop_at[1] + 1, "<I", 0xFFFFFFFF), "fbx",
     "a 'S' property runs past its property list")
recs, geo, model = scene(extra_props=[array("b", [1, 0, 1]), I(3)])
case("fbx_bool_array_not_last.fbx", bytes(fbx(recs)), "fbx", "a 'b' array that is not the record's last property")
recs, geo, model = scene()
data = fbx(recs)
sentinel = struct.unpack_from("<I", data, geo.at)[0] - 13
case("fbx_sentinel_not_zero.fbx", patch(data, sentinel + 3, "<B", 7), "fbx", "the null record closing the nested list is not all zero")
# 100 records nested one in the next.
inner = Rec("Leaf", [I(1)])
for i in range(100):
    inner = Rec("N%d" % i, [], [inner])
recs, geo, model = scene(extra_objects=[inner])
case("fbx_nested_100_deep.fbx", bytes(fbx(recs)), "fbx", "records nested more than 64 deep")
case("fbx_truncated_header.fbx", good_fbx[:20], "fbx", "the file ends inside the 27-byte header")
case("fbx_bad_magic_tail.fbx", good_fbx[:18] + b"\0\0\0\0\0" + good_fbx[23:], "fbx", "the header is not")
case("fbx_version_zero.fbx", patch(bytearray(good_fbx), 23, "<I", 0), "fbx", "version 0 is not an FBX version")
case("fbx_truncated_mid_record.fbx", good_fbx[:len(good_fbx) // 2], "fbx", "past the end of the file")
case("fbx_truncated_mid_header.fbx", good_fbx[:29], "fbx", "the file ends inside a record header")
# FBX 7500 and later: 64-bit header words.
recs, geo, model = scene()
data = fbx(recs, 7500)
case("fbx7500_end_offset_huge.fbx", patch(data, geo.children[0].at, "<Q", 0xFFFFFFFFFFFFFFFF), "fbx",
     "a record ends at byte 18446744073709551615")
data = fbx(recs, 7500)
case("fbx7500_property_list_huge.fbx", patch(data, geo.children[0].at + 16, "<Q", 0xFFFFFFFFFFFFFFF0), "fbx",
     "the property list (18446744073709551600 bytes) runs past")
data = fbx(recs, 7500)
case("fbx7500_as_7400.fbx", patch(data, 23, "<I", 7400), "fbx", "a null record before the end of a list")

# Found by tools/fuzz.sh (minimized): a skin cluster naming a vertex its mesh does not have
# makes assimp's converter fail an ai_assert and abort the process.


def skinned(indexes, encoding=None):
    """The triangle skinned to one bone: Cluster -> Skin -> Geometry, bone Model -> Cluster."""
    recs, geo, model = scene()
    identity = array("d", [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])
    recs[1].children += [
        Rec("Deformer", [L(300), S("Skin\0\x01Deformer"), S("Skin")], [Rec("Version", [I(101)])]),
        Rec("Deformer", [L(400), S("Bone\0\x01SubDeformer"), S("Cluster")], [
            Rec("Version", [I(100)]),
            Rec("Indexes", [array("i", indexes, encoding=encoding)]),
            Rec("Weights", [array("d", [1.0] * len(indexes), encoding=encoding)]),
            Rec("Transform", [identity]), Rec("TransformLink", [identity])]),
        Rec("Model", [L(500), S("Bone\0\x01Model"), S("LimbNode")], [Rec("Version", [I(232)])]),
    ]
    recs[2].children += [Rec("C", [S("OO"), L(300), L(100)]), Rec("C", [S("OO"), L(400), L(300)]),
                         Rec("C", [S("OO"), L(500), L(400)]), Rec("C", [S("OO"), L(500), L(0)])]
    return bytes(fbx(recs))


case("fbx_skin_control.fbx", skinned([0, 1, 2]), "fbx", "-", "OK")
case("fbx_skin_index_past_mesh.fbx", skinned([0, 1, 3]), "fbx",
     "(Objects/Deformer/Indexes): skin cluster 400 names vertex 3, and geometry 100 has 3")
case("fbx_skin_index_past_mesh_zlib.fbx", skinned([0, 1, 1073741878], encoding=1), "fbx",
     "skin cluster 400 names vertex 1073741878, and geometry 100 has 3")

# --- FBX ASCII ------------------------------------------------------------------------------
ASCII = "; FBX 7.4.0 project file\nFBXHeaderExtension:  {\n\tFBXHeaderVersion: 1003\n\tFBXVersion: 7400\n}\n"
case("fbx_ascii_control.fbx", ASCII + "Objects: {\n}\nConnections: {\n}\n", "fbx", "-", "OK")
case("fbx_ascii_nested_100_deep.fbx", ASCII + "Objects: {\n" + "A: {\n" * 100 + "}\n" * 101, "fbx",
     "braces nested more than 64 deep")
case("fbx_ascii_huge_count.fbx", ASCII + "Objects: {\n Geometry: 1, \"Geometry::\", \"Mesh\" {\n"
     "  Vertices: *4000000000 {\n   a: 0,0,0\n  }\n }\n}\n", "fbx", "line 8: '*4000000000' declares more elements than the file has bytes")
case("fbx_ascii_stray_brace.fbx", ASCII + "}\n", "fbx", "line 6: a '}' without its '{'")
case("fbx_ascii_unclosed.fbx", ASCII + "Objects: {\n Model: 1, \"Model::a\", \"Null\" {\n", "fbx", "the file ends inside 2 open '{'")
# Braces inside strings and comments do not count.
case("fbx_ascii_braces_in_strings.fbx", ASCII + "; }}}\nObjects: {\n Model: 1, \"Model::}}\", \"Null\" {\n }\n", "fbx",
     "the file ends inside 1 open '{'")

# Found by tools/fuzz.sh (minimized): assimp frees an embedded texture's buffer twice when
# its base64 decodes to another size than it computed (an invalid character, or padding that
# does not fit the length); an unquoted value makes it read before the string.
VIDEO = (ASCII + "Objects:  {\n\tVideo: 1, \"Video::tex\", \"Clip\" {\n\t\tContent: ,\n %s\n\t}\n"
         "\tTexture: 2, \"Texture::tex\", \"\" {\n\t}\n}\nConnections:  {\n\tC: \"OO\",1,2\n}\n")
case("fbx_ascii_content_control.fbx", VIDEO % '"AAAAAAAA"', "fbx", "-", "OK")
case("fbx_ascii_content_not_base64.fbx", VIDEO % '"AAAA&AAA"', "fbx",
     "line 9: embedded Content has '&' at character 5, not base64")
case("fbx_ascii_content_bad_padding.fbx", VIDEO % '"AAAA=="', "fbx", "embedded Content of 6 characters, not whole base64")
case("fbx_ascii_content_padding_inside.fbx", VIDEO % '"AA=AAAAA"', "fbx", "has '=' at character 3")
case("fbx_ascii_content_unquoted.fbx", VIDEO % '"AAAAAAAA", 5', "fbx", "embedded Content holds '5', not a quoted base64 string")

# --- Written --------------------------------------------------------------------------------


def main():
    os.makedirs(OUT, exist_ok=True)
    names = set()
    for name, data, hint, code, fragment in cases:
        assert name not in names, name
        names.add(name)
        with open(os.path.join(OUT, name), "wb") as f:
            f.write(data)
    with open(os.path.join(OUT, "expected.txt"), "w") as f:
        f.write("# Written by tools/fuzz/make_hostile.py. One file a line: name, format hint, ErrorCode,\n"
                "# then a fragment of the message. HostileCorpus.EveryFileGetsItsError replays each.\n")
        for name, data, hint, code, fragment in cases:
            f.write("%s %s %s %s\n" % (name, hint, code, fragment))
    print("wrote %d files to %s" % (len(cases), OUT))


if __name__ == "__main__":
    main()
