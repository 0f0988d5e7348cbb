// BVH reading and writing: conventions, channel orders, units, axes, round trips, and refusal of broken files.
#include "animation/motion/bvh.hpp"
#include "core/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace porter;
using namespace porter::animation;

namespace {

const std::string kShared = PORTER_SHARED_DIR;
const std::string kMocap = kShared + "/data/mocap";

bool haveSharedData() { return std::filesystem::exists(kShared + "/data"); }

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// World positions of every joint and end site.
std::vector<Vec3> worldPoints(const Clip& clip, size_t frame) {
  const auto w = forwardKinematics(clip.skeleton, clip.frames.at(frame));
  std::vector<Vec3> pts;
  for (size_t j = 0; j < w.size(); ++j) {
    pts.push_back(w[j].translation());
    for (const Vec3& e : clip.skeleton.joints[j].endSites) pts.push_back(w[j] * e);
  }
  return pts;
}

void expectSameClip(const Clip& a, const Clip& b, double tol) {
  ASSERT_EQ(a.skeleton.joints.size(), b.skeleton.joints.size());
  ASSERT_EQ(a.frames.size(), b.frames.size());
  EXPECT_NEAR(a.frameTime, b.frameTime, 1e-9);
  for (size_t j = 0; j < a.skeleton.joints.size(); ++j) {
    const auto &ja = a.skeleton.joints[j], &jb = b.skeleton.joints[j];
    EXPECT_EQ(ja.name, jb.name);
    EXPECT_EQ(ja.parent, jb.parent);
    EXPECT_EQ(ja.channels, jb.channels);
    EXPECT_LT((ja.offset - jb.offset).norm(), tol);
    ASSERT_EQ(ja.endSites.size(), jb.endSites.size());
    for (size_t e = 0; e < ja.endSites.size(); ++e) EXPECT_LT((ja.endSites[e] - jb.endSites[e]).norm(), tol);
  }
  double worstT = 0, worstR = 0;
  for (size_t f = 0; f < a.frames.size(); ++f)
    for (size_t j = 0; j < a.skeleton.joints.size(); ++j) {
      worstT = std::max(worstT, (a.frames[f].translations[j] - b.frames[f].translations[j]).norm());
      worstR = std::max(worstR, a.frames[f].rotations[j].angularDistance(b.frames[f].rotations[j]));
    }
  EXPECT_LT(worstT, tol);
  EXPECT_LT(worstR, tol);
}

// ---- A synthetic skeleton and motion given in Porter's frame, written as BVH in any order, unit and frame. ----

struct SynthJoint {
  std::string name;
  int parent;
  Vec3 offset;  // Porter frame, metres
  bool endSite;
};

const std::vector<SynthJoint> kSynthSkeleton = {
    {"hips", -1, Vec3(0, 0, 0), false},          {"spine", 0, Vec3(0, 0, 0.25), false},
    {"head", 1, Vec3(0.02, 0, 0.45), true},      {"leftUpLeg", 0, Vec3(0, 0.1, -0.05), false},
    {"leftLeg", 3, Vec3(0, 0, -0.42), false},    {"leftFoot", 4, Vec3(0, 0, -0.4), true},
    {"rightUpLeg", 0, Vec3(0, -0.1, -0.05), false}, {"rightFoot", 6, Vec3(0.05, 0, -0.82), true},
};
const Vec3 kSynthEndSite(0.1, 0, -0.05);

struct SynthMotion {
  std::vector<Vec3> root;                 // per frame, Porter frame, metres
  std::vector<std::vector<Mat3>> rot;     // per frame per joint local rotation, Porter frame
};

SynthMotion makeSynthMotion(int frames, std::uint64_t seed) {
  Rng rng(seed);
  SynthMotion m;
  for (int f = 0; f < frames; ++f) {
    m.root.emplace_back(0.03 * f, 0.01 * f, 0.9 + 0.02 * std::sin(0.3 * f));
    std::vector<Mat3> r;
    for (size_t j = 0; j < kSynthSkeleton.size(); ++j) r.push_back(rng.uniformRotation().toRotationMatrix());
    m.rot.push_back(r);
  }
  return m;
}

// Expected world points (joints and end sites) in Porter's frame, computed without the parser.
std::vector<Vec3> synthWorldPoints(const SynthMotion& m, int f) {
  std::vector<Mat3> R(kSynthSkeleton.size());
  std::vector<Vec3> p(kSynthSkeleton.size());
  std::vector<Vec3> pts;
  for (size_t j = 0; j < kSynthSkeleton.size(); ++j) {
    const auto& s = kSynthSkeleton[j];
    if (s.parent < 0) {
      R[j] = m.rot[size_t(f)][j];
      p[j] = m.root[size_t(f)];
    } else {
      R[j] = R[size_t(s.parent)] * m.rot[size_t(f)][j];
      p[j] = p[size_t(s.parent)] + R[size_t(s.parent)] * s.offset;
    }
    pts.push_back(p[j]);
    if (s.endSite) pts.push_back(p[j] + R[j] * kSynthEndSite);
  }
  return pts;
}

int axisIndex(char c) { return c - 'X'; }

// BVH text of the synthetic motion. order: rotation channel order such as "ZXY"; M: file -> Porter rotation;
// unitsPerMetre: 100 for centimetres. Euler angles come from Eigen, not from the code under test.
std::string synthBvh(const SynthMotion& m, const std::string& order, const Mat3& M, double unitsPerMetre) {
  std::ostringstream o;
  o.precision(17);
  auto vec = [&](const Vec3& v) {
    const Vec3 w = unitsPerMetre * (M.transpose() * v);
    return std::to_string(w.x()) + " " + std::to_string(w.y()) + " " + std::to_string(w.z());
  };
  auto rotChannels = [&] {
    std::string s;
    for (char c : order) s += std::string(" ") + c + "rotation";
    return s;
  };
  o << "HIERARCHY\n";
  // Depth-first, children in index order, which is how kSynthSkeleton is listed.
  std::vector<int> depth(kSynthSkeleton.size(), 0);
  std::vector<int> open;  // stack of joints whose '}' is pending
  for (size_t j = 0; j < kSynthSkeleton.size(); ++j) {
    const auto& s = kSynthSkeleton[j];
    while (!open.empty() && open.back() != s.parent) {
      const int k = open.back();
      open.pop_back();
      if (kSynthSkeleton[size_t(k)].endSite)
        o << std::string(size_t(depth[size_t(k)]) + 1, ' ') << "End Site\n { OFFSET " << vec(kSynthEndSite) << " }\n";
      o << std::string(size_t(depth[size_t(k)]), ' ') << "}\n";
    }
    depth[j] = int(open.size());
    o << std::string(size_t(depth[j]), ' ') << (s.parent < 0 ? "ROOT " : "JOINT ") << s.name << "\n{\n";
    o << "OFFSET " << vec(s.offset) << "\n";
    o << "CHANNELS " << (s.parent < 0 ? "6 Xposition Yposition Zposition" : "3") << rotChannels() << "\n";
    open.push_back(int(j));
  }
  while (!open.empty()) {
    const int k = open.back();
    open.pop_back();
    if (kSynthSkeleton[size_t(k)].endSite) o << "End Site\n{\nOFFSET " << vec(kSynthEndSite) << "\n}\n";
    o << "}\n";
  }
  o << "MOTION\nFrames: " << m.root.size() << "\nFrame Time: 0.0333333\n";
  for (size_t f = 0; f < m.root.size(); ++f) {
    const Vec3 r = unitsPerMetre * (M.transpose() * m.root[f]);
    o << r.x() << ' ' << r.y() << ' ' << r.z();
    for (size_t j = 0; j < kSynthSkeleton.size(); ++j) {
      const Mat3 Rf = M.transpose() * m.rot[f][j] * M;
      const Vec3 a = Rf.eulerAngles(axisIndex(order[0]), axisIndex(order[1]), axisIndex(order[2])) * 180.0 / kPi;
      o << ' ' << a[0] << ' ' << a[1] << ' ' << a[2];
    }
    o << '\n';
  }
  return o.str();
}

// The Y-up, +Z-facing file frame (BVH's usual) as rows forward, left, up: Porter = M * file.
Mat3 yUpFrame() {
  Mat3 M;
  M << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  return M;
}

void expectPointsNear(const std::vector<Vec3>& got, const std::vector<Vec3>& want, double tol) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < got.size(); ++i) EXPECT_LT((got[i] - want[i]).norm(), tol) << "point " << i;
}

const char* kMinimal = R"(HIERARCHY
ROOT hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT nose
  {
    OFFSET 0 0 10
    End Site
    {
      OFFSET 0 0 5
    }
  }
  JOINT leftHip
  {
    OFFSET 10 0 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0 -80 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.04
0 90 0 0 0 0 0 0 0
100 90 50 0 0 90 0 0 0
)";

}  // namespace

TEST(Bvh, MinimalFileIsInPorterConvention) {
  const Clip c = parseBvh(kMinimal, "minimal.bvh");
  ASSERT_EQ(c.skeleton.joints.size(), 3u);
  EXPECT_EQ(c.skeleton.find("leftHip"), 2);
  EXPECT_EQ(c.skeleton.find("nobody"), -1);
  EXPECT_EQ(c.skeleton.channelCount(), 9);
  EXPECT_DOUBLE_EQ(c.frameTime, 0.04);
  ASSERT_EQ(c.frames.size(), 2u);
  EXPECT_NEAR(c.duration(), 0.04, 1e-12);
  // Skeleton 10 + 80 units tall: centimetres. Y up -> Z up; the file's +Z (forward) -> +X; its +X (left) -> +Y.
  const auto w0 = forwardKinematics(c.skeleton, c.frames[0]);
  EXPECT_LT((w0[0].translation() - Vec3(0, 0, 0.9)).norm(), 1e-12);
  EXPECT_LT((w0[1].translation() - Vec3(0.1, 0, 0.9)).norm(), 1e-12);
  EXPECT_LT((w0[2].translation() - Vec3(0, 0.1, 0.9)).norm(), 1e-12);
  EXPECT_LT((w0[2] * c.skeleton.joints[2].endSites[0] - Vec3(0, 0.1, 0.1)).norm(), 1e-12);
  // Frame 1: moved 1 m left and 0.5 m forward, yawed +90 deg about up: a left turn, so the nose points +Y.
  const auto w1 = forwardKinematics(c.skeleton, c.frames[1]);
  EXPECT_LT((w1[0].translation() - Vec3(0.5, 1.0, 0.9)).norm(), 1e-12);
  EXPECT_LT((w1[1].translation() - Vec3(0.5, 1.1, 0.9)).norm(), 1e-12);
  EXPECT_LT((w1[2].translation() - Vec3(0.4, 1.0, 0.9)).norm(), 1e-12);
}

TEST(Bvh, AnyChannelOrderGivesTheSameMotion) {
  const SynthMotion m = makeSynthMotion(12, 7);
  for (const std::string order : {"XYZ", "ZXY", "YZX", "ZYX", "XZY", "YXZ"}) {
    SCOPED_TRACE(order);
    const Clip c = parseBvh(synthBvh(m, order, yUpFrame(), 100), "synth_" + order + ".bvh");
    ASSERT_EQ(c.frames.size(), 12u);
    for (int f = 0; f < 12; ++f) expectPointsNear(worldPoints(c, size_t(f)), synthWorldPoints(m, f), 1e-5);
  }
}

TEST(Bvh, PositionChannelsOnAnyJointInAnyOrder) {
  const std::string text = R"(HIERARCHY
ROOT base
{
  OFFSET 0 0 0
  CHANNELS 3 Yrotation Zposition Xposition
  JOINT slider
  {
    OFFSET 0.1 0.2 0.3
    CHANNELS 2 Yposition Xrotation
    End Site
    {
      OFFSET 0 0 0.5
    }
  }
}
MOTION
Frames: 1
Frame Time: 0.01
90 2 3 -0.7 90
)";
  BvhOptions opt;
  opt.unitScale = 1;  // metres
  const Clip c = parseBvh(text, "slider.bvh", opt);
  // File frame: root at (3, 0, 2) (y keeps the zero offset); slider at the offset with y replaced by -0.7.
  const Mat3 M = yUpFrame();
  EXPECT_LT((c.frames[0].root() - M * Vec3(3, 0, 2)).norm(), 1e-12);
  EXPECT_LT((c.frames[0].translations[1] - M * Vec3(0.1, -0.7, 0.3)).norm(), 1e-12);
  // End site: Rx(90) turns file +Z into -Y, then the root's Ry(90) leaves -Y alone.
  const auto w = forwardKinematics(c.skeleton, c.frames[0]);
  const Mat3 Ry = Eigen::AngleAxisd(kPi / 2, Vec3::UnitY()).toRotationMatrix();
  const Vec3 slider = Vec3(3, 0, 2) + Ry * Vec3(0.1, -0.7, 0.3);
  EXPECT_LT((w[1].translation() - M * slider).norm(), 1e-12);
  EXPECT_LT((w[1] * c.skeleton.joints[1].endSites[0] - M * (slider + Vec3(0, -0.5, 0))).norm(), 1e-12);
  // And it survives a round trip with its odd channel lists.
  expectSameClip(c, parseBvh(formatBvh(c, opt), "again.bvh", opt), 1e-9);
}

TEST(Bvh, CentimetresAndMetresAgree) {
  const SynthMotion m = makeSynthMotion(5, 11);
  const Clip cm = parseBvh(synthBvh(m, "ZXY", yUpFrame(), 100), "cm.bvh");
  const Clip metres = parseBvh(synthBvh(m, "ZXY", yUpFrame(), 1), "m.bvh");
  for (int f = 0; f < 5; ++f) {
    expectPointsNear(worldPoints(cm, size_t(f)), synthWorldPoints(m, f), 1e-5);
    expectPointsNear(worldPoints(metres, size_t(f)), synthWorldPoints(m, f), 1e-5);
  }
  // The unit can be forced: the centimetre file read as metres is 100 times larger.
  BvhOptions asMetres;
  asMetres.unitScale = 1;
  const Clip big = parseBvh(synthBvh(m, "ZXY", yUpFrame(), 100), "cm.bvh", asMetres);
  EXPECT_LT((big.frames[2].root() - 100 * m.root[2]).norm(), 1e-4);
  EXPECT_LT((big.skeleton.joints[4].offset - 100 * kSynthSkeleton[4].offset).norm(), 1e-4);
}

TEST(Bvh, YUpAndZUpAgree) {
  const SynthMotion m = makeSynthMotion(6, 3);
  BvhOptions zUp;
  zUp.up = Axis::PosZ;  // default forward for Z up is +X: Porter's own frame
  const Clip y = parseBvh(synthBvh(m, "XYZ", yUpFrame(), 100), "yup.bvh");
  const Clip z = parseBvh(synthBvh(m, "XYZ", Mat3::Identity(), 100), "zup.bvh", zUp);
  // A Z-up file whose character faces -Y (Blender's front view).
  BvhOptions zUpFacingNegY;
  zUpFacingNegY.up = Axis::PosZ;
  zUpFacingNegY.forward = Axis::NegY;
  Mat3 negY;  // rows: forward, left, up in file coordinates
  negY << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  EXPECT_LT((bvhToPorterFrame(zUpFacingNegY) - negY).norm(), 1e-12);
  const Clip zn = parseBvh(synthBvh(m, "YXZ", negY, 1), "zup_negy.bvh", zUpFacingNegY);
  for (int f = 0; f < 6; ++f) {
    const auto want = synthWorldPoints(m, f);
    expectPointsNear(worldPoints(y, size_t(f)), want, 1e-5);
    expectPointsNear(worldPoints(z, size_t(f)), want, 1e-5);
    expectPointsNear(worldPoints(zn, size_t(f)), want, 1e-5);
  }
  EXPECT_LT((bvhToPorterFrame(BvhOptions{}) - yUpFrame()).norm(), 1e-12);
  BvhOptions bad;
  bad.forward = Axis::NegY;  // parallel to the default up
  EXPECT_THROW(bvhToPorterFrame(bad), Error);
  EXPECT_THROW(parseBvh(kMinimal, "x.bvh", bad), Error);
}

TEST(Bvh, WriterRoundTripsRandomRotationsInEveryOrderAndFrame) {
  const SynthMotion m = makeSynthMotion(8, 5);
  Clip c = parseBvh(synthBvh(m, "ZXY", yUpFrame(), 100), "synth.bvh");
  // Gimbal lock: the middle angle at +-90 deg.
  c.frames[0].rotations[1] = Quat(Eigen::AngleAxisd(kPi / 2, Vec3::UnitY()) * Eigen::AngleAxisd(0.3, Vec3::UnitZ()));
  c.frames[1].rotations[1] = Quat(Eigen::AngleAxisd(-kPi / 2, Vec3::UnitX()) * Eigen::AngleAxisd(0.3, Vec3::UnitY()));
  const std::vector<std::vector<Channel>> orders = {
      {Channel::Xrotation, Channel::Yrotation, Channel::Zrotation}, {Channel::Xrotation, Channel::Zrotation, Channel::Yrotation},
      {Channel::Yrotation, Channel::Xrotation, Channel::Zrotation}, {Channel::Yrotation, Channel::Zrotation, Channel::Xrotation},
      {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation}, {Channel::Zrotation, Channel::Yrotation, Channel::Xrotation}};
  for (const auto& order : orders) {
    for (size_t j = 1; j < c.skeleton.joints.size(); ++j) c.skeleton.joints[j].channels = order;
    for (const Axis up : {Axis::PosY, Axis::PosZ, Axis::NegX}) {
      for (const double unit : {0.0, 1.0, 0.0254}) {
        BvhOptions opt;
        opt.up = up;
        opt.unitScale = unit;
        SCOPED_TRACE(std::string(channelName(order[0])) + channelName(order[1]) + " up " + std::to_string(int(up)) +
                     " unit " + std::to_string(unit));
        const Clip back = parseBvh(formatBvh(c, opt), "back.bvh", opt);
        expectSameClip(c, back, 1e-6);
      }
    }
  }
}

TEST(Bvh, RealClipRoundTrip) {
  if (!haveSharedData()) GTEST_SKIP() << "no " << kShared << "/data";
  const std::string path = kMocap + "/cmu_16_27_walk_fast_turn_left_90.bvh";
  const Clip c = readBvh(path);
  EXPECT_EQ(c.name, path);
  ASSERT_EQ(c.skeleton.joints.size(), 19u);
  EXPECT_EQ(c.skeleton.channelCount(), 60);
  ASSERT_EQ(c.frames.size(), 60u);
  EXPECT_NEAR(c.frameTime, 1.0 / 30, 1e-6);
  EXPECT_EQ(c.skeleton.joints[0].name, "pelvis");
  // The README: centimetres, Y up, the character faces +Z with its left on +X; pelvis 0.83-0.86 m high.
  EXPECT_NEAR(c.skeleton.joints[size_t(c.skeleton.find("lfemur"))].offset.y(), 0.11446, 1e-9);
  for (const auto& f : c.frames) {
    EXPECT_GT(f.root().z(), 0.75);
    EXPECT_LT(f.root().z(), 0.95);
  }
  const std::string tmp = (std::filesystem::temp_directory_path() / "porter_test_bvh_roundtrip.bvh").string();
  writeBvh(c, tmp);
  expectSameClip(c, readBvh(tmp), 1e-6);
  // In metres and Z up as well.
  BvhOptions opt;
  opt.unitScale = 1;
  opt.up = Axis::PosZ;
  writeBvh(c, tmp, opt);
  expectSameClip(c, readBvh(tmp, opt), 1e-6);
  std::filesystem::remove(tmp);
  // The written file is ordinary BVH: the same channels per line, the same number of lines per frame.
  const std::string text = formatBvh(c);
  EXPECT_EQ(text.rfind("HIERARCHY\nROOT pelvis\n", 0), 0u);
  EXPECT_NE(text.find("Frames: 60\n"), std::string::npos);
}

TEST(Bvh, ReadsEveryRealClip) {
  if (!haveSharedData()) GTEST_SKIP() << "no " << kShared << "/data";
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(kMocap)) {
    if (e.path().extension() != ".bvh") continue;
    const Clip c = readBvh(e.path().string());
    EXPECT_EQ(c.skeleton.joints.size(), 19u) << e.path();
    EXPECT_GT(c.frames.size(), 50u) << e.path();
    ++files;
  }
  EXPECT_EQ(files, 12);
}

namespace {

// A small valid file; the bad cases below change one line of it. Line numbers are 1-based.
const char* kGood =
    "HIERARCHY\n"                                  // 1
    "ROOT hips\n"                                  // 2
    "{\n"                                          // 3
    "\tOFFSET 0 0 0\n"                             // 4
    "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"  // 5
    "\tJOINT leg\n"                                // 6
    "\t{\n"                                        // 7
    "\t\tOFFSET 10 -40 0\n"                        // 8
    "\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n"  // 9
    "\t\tEnd Site\n"                               // 10
    "\t\t{\n"                                      // 11
    "\t\t\tOFFSET 0 -40 0\n"                       // 12
    "\t\t}\n"                                      // 13
    "\t}\n"                                        // 14
    "}\n"                                          // 15
    "MOTION\n"                                     // 16
    "Frames: 2\n"                                  // 17
    "Frame Time: 0.0333333\n"                      // 18
    "0 90 0 0 0 0 1 2 3\n"                         // 19
    "1 90 0 0 0 0 1 2 3\n";                        // 20

std::string replaceLine(const std::string& text, int line, const std::string& with) {
  std::istringstream in(text);
  std::string l, out;
  for (int n = 1; std::getline(in, l); ++n) out += (n == line ? with : l) + "\n";
  return out;
}

void expectRefused(const std::string& text, int line, const std::string& what) {
  try {
    parseBvh(text, "bad.bvh");
    ADD_FAILURE() << "accepted; expected an error on line " << line << " about " << what;
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "bad.bvh");
    EXPECT_EQ(e.where(), "line " + std::to_string(line)) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("line " + std::to_string(line)), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(Bvh, GoodFileParses) {
  const Clip c = parseBvh(kGood, "good.bvh");
  EXPECT_EQ(c.frames.size(), 2u);
  // CRLF line ends and a byte-order mark change nothing.
  std::string crlf = "\xEF\xBB\xBF";
  for (char ch : std::string(kGood)) crlf += ch == '\n' ? std::string("\r\n") : std::string(1, ch);
  expectSameClip(c, parseBvh(crlf, "crlf.bvh"), 1e-12);
}

TEST(Bvh, BrokenFilesAreRefusedWithTheirLine) {
  const std::string g = kGood;
  expectRefused("", 1, "expected HIERARCHY");
  expectRefused(replaceLine(g, 1, "HIERARCHIE"), 1, "expected HIERARCHY");
  expectRefused(replaceLine(g, 2, "ROOT"), 2, "expected a joint name");
  expectRefused(replaceLine(g, 3, ""), 4, "expected '{'");                    // missing opening brace
  expectRefused(replaceLine(g, 14, ""), 16, "unknown keyword 'MOTION'");      // missing closing brace
  expectRefused(g.substr(0, g.find("\t}\n}\n")), 13, "unexpected end of file"); // hierarchy cut short
  expectRefused(replaceLine(g, 4, "\tOFFSET 0 zero 0"), 4, "expected a number for OFFSET");
  expectRefused(replaceLine(g, 8, "\t\tOFFSET 10 -40"), 8, "expected 3 numbers after OFFSET");
  expectRefused(replaceLine(g, 8, "\t\tOFSET 10 -40 0"), 8, "unknown keyword 'OFSET'");
  expectRefused(replaceLine(g, 8, "\t\tOFFSET 10 nan 0"), 8, "finite");
  expectRefused(replaceLine(g, 9, "\t\tCHANNELS 3 Zrotation Xrotation"), 9, "CHANNELS 3 lists 2 channels");
  expectRefused(replaceLine(g, 9, "\t\tCHANNELS 2 Zrotation Xrotation Yrotation"), 9, "lists more channels");
  expectRefused(replaceLine(g, 9, "\t\tCHANNELS 3 Zrotation Xrotation Wrotation"), 9, "expected a channel name");
  expectRefused(replaceLine(g, 9, "\t\tCHANNELS 3 Zrotation Xrotation Zrotation"), 9, "listed twice");
  expectRefused(replaceLine(g, 9, "\t\tCHANNELS 9 Zrotation Xrotation Yrotation"), 9, "from 0 to 6");
  expectRefused(replaceLine(g, 9, "\t\tCHANNELS three Zrotation Xrotation Yrotation"), 9, "channel count");
  expectRefused(replaceLine(g, 10, "\t\tEnd Sight"), 10, "expected 'Site'");
  expectRefused(replaceLine(g, 12, "\t\t\tOFFSTE 0 -40 0"), 12, "expected OFFSET in End Site");
  expectRefused(replaceLine(g, 16, "MOTIONS"), 16, "expected ROOT or MOTION");
  expectRefused(g.substr(0, g.find("MOTION")), 15, "expected ROOT or MOTION");  // no MOTION at all
  expectRefused(replaceLine(g, 17, "Frame: 2"), 17, "expected 'Frames: <count>'");
  expectRefused(replaceLine(g, 17, "Frames: -2"), 17, "frame count");
  expectRefused(replaceLine(g, 17, "Frames: two"), 17, "frame count");
  expectRefused(replaceLine(g, 18, "Frame Time: 0"), 18, "positive number of seconds");
  expectRefused(replaceLine(g, 18, "Frame Time: nan"), 18, "positive number of seconds");
  expectRefused(g.substr(0, g.find("Frame Time")), 17, "truncated MOTION: expected 'Frame Time");
  expectRefused(replaceLine(g, 19, "0 90 0 0 0 0 1 2"), 19, "expected 9 values, found 8");      // too few
  expectRefused(replaceLine(g, 20, "1 90 0 0 0 0 1 2 3 4"), 20, "expected 9 values, found more");
  expectRefused(replaceLine(g, 20, "1 90 0 0 0 0 1 2,5 3"), 20, "expected a number for value 8");
  expectRefused(replaceLine(g, 19, "0 90 0 0 nan 0 1 2 3"), 19, "value 5 is not a finite number");
  expectRefused(replaceLine(g, 19, "0 90 0 0 -inf 0 1 2 3"), 19, "not a finite number");
  expectRefused(replaceLine(g, 19, "0 90 0 0 1.#QNAN 0 1 2 3"), 19, "expected a number for value 5");
  expectRefused(replaceLine(g, 20, "1 90 0 0 0 0 1e999 2 3"), 20, "expected a number for value 7");
  expectRefused(replaceLine(g, 17, "Frames: 3"), 20, "truncated MOTION: 'Frames: 3' but 2 frame lines");
  expectRefused(replaceLine(g, 17, "Frames: 1"), 20, "more frame lines than 'Frames: 1'");
  expectRefused(g.substr(0, g.size() - 3), 20, "expected 9 values, found 8");  // cut inside the last frame
}

TEST(Bvh, HostileSizesAreRefused) {
  // Nesting deeper than any skeleton: refused before the stack is at risk.
  std::string deep = "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\n";
  for (int i = 0; i < 2000; ++i) deep += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\n";
  try {
    parseBvh(deep, "deep.bvh");
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("nested deeper"), std::string::npos) << e.what();
  }
  // A huge frame count is only a count: nothing is allocated for it.
  const std::string g = kGood;
  expectRefused(replaceLine(g, 17, "Frames: 999999999999999"), 20, "truncated MOTION");
  expectRefused(replaceLine(g, 17, "Frames: 99999999999999999999999999"), 17, "frame count");
}

TEST(Bvh, TruncatedAndCorruptedRealClipNeverCrashes) {
  if (!haveSharedData()) GTEST_SKIP() << "no " << kShared << "/data";
  const std::string text = slurp(kMocap + "/cmu_16_27_walk_fast_turn_left_90.bvh");
  ASSERT_GT(text.size(), 10000u);
  int refused = 0, accepted = 0;
  auto attempt = [&](const std::string& t) {
    try {
      const Clip c = parseBvh(t, "fuzz.bvh");
      // Whatever is accepted is consistent.
      for (const auto& f : c.frames) {
        ASSERT_EQ(f.translations.size(), c.skeleton.joints.size());
        ASSERT_EQ(f.rotations.size(), c.skeleton.joints.size());
      }
      ++accepted;
    } catch (const Error& e) {
      EXPECT_EQ(e.where().rfind("line ", 0), 0u) << e.what();
      ++refused;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not a porter::Error: " << e.what();
    }
  };
  Rng rng(2006);
  const char junk[] = {'x', '{', '}', '\n', ' ', '-', '.', 'e', '9', '\0', ':', '\r', '\t', char(0xff)};
  // The hierarchy is the first ~4,000 bytes: probe it densely, the frames more sparsely.
  for (size_t pos = 0; pos < text.size(); pos += (pos < 4000 ? 7 : 211)) {
    attempt(text.substr(0, pos));                                    // truncated
    std::string t = text;
    t[pos] = junk[size_t(rng.uniformInt(0, int(sizeof junk) - 1))];  // one byte changed
    attempt(t);
    t = text;
    t.erase(pos, size_t(rng.uniformInt(1, 40)));                     // a run deleted
    attempt(t);
    t = text;
    const size_t eol = t.find('\n', pos);
    if (eol != std::string::npos) t.insert(pos, t.substr(pos, eol - pos + 1));  // part of a line repeated
    attempt(t);
  }
  attempt(text);
  EXPECT_GT(refused, 1000);
  EXPECT_GE(accepted, 1);
}

TEST(Bvh, UnreadableAndUnwritableFilesAreErrors) {
  try {
    readBvh("/nonexistent/dir/walk.bvh");
    ADD_FAILURE() << "read a missing file";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "/nonexistent/dir/walk.bvh");
  }
  const Clip c = parseBvh(kGood, "good.bvh");
  EXPECT_THROW(writeBvh(c, "/nonexistent/dir/out.bvh"), Error);
}

TEST(Bvh, WriterRefusesInconsistentClips) {
  const Clip good = parseBvh(kGood, "good.bvh");
  Clip c = good;
  c.frames[1].rotations.pop_back();
  EXPECT_THROW(formatBvh(c), Error);
  c = good;
  c.skeleton.joints[1].parent = 5;
  EXPECT_THROW(formatBvh(c), Error);
  c = good;
  c.skeleton.joints[1].name = "two\nlines";
  EXPECT_THROW(formatBvh(c), Error);
  c = good;
  c.frameTime = 0;
  EXPECT_THROW(formatBvh(c), Error);
  c = good;
  c.frames[0].translations[0].x() = std::nan("");
  EXPECT_THROW(formatBvh(c), Error);
  EXPECT_NO_THROW(formatBvh(good));
}
