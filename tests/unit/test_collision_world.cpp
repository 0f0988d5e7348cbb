#include <gtest/gtest.h>

#include "core/collision_world.hpp"
#include "core/error.hpp"
#include "core/primitives.hpp"

using namespace porter;

namespace {

/// A U open towards +Z: a base bar x in [-w, w], z in [0, 0.1] and two arms 0.1 thick up to z = 0.6;
/// y in [-0.2, 0.2]. The notch is x in (-w + 0.1, w - 0.1), z > 0.1.
TriangleMesh uShape(double w = 0.5) {
  TriangleMesh m;
  m.append(boxMesh(Vec3(w, 0.2, 0.05)), makePose(Vec3(0, 0, 0.05)));
  m.append(boxMesh(Vec3(0.05, 0.2, 0.25)), makePose(Vec3(-w + 0.05, 0, 0.35)));
  m.append(boxMesh(Vec3(0.05, 0.2, 0.25)), makePose(Vec3(w - 0.05, 0, 0.35)));
  return m;
}

/// A 20 x 20 m floor whose top is z = 0, as a flat grid of triangles.
TriangleMesh floorGrid(int n = 20) {
  TriangleMesh m;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) m.vertices.emplace_back(-10 + 20.0 * i / n, -10 + 20.0 * j / n, 0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int a = i * (n + 1) + j, b = a + n + 1;
      m.triangles.push_back({a, b, b + 1});
      m.triangles.push_back({a, b + 1, a + 1});
    }
  return m;
}

Shape shrunk(const Shape& s, double d) {
  switch (s.kind) {
    case Shape::Kind::Box: return makeBox(s.halfExtents - Vec3::Constant(d), s.offset);
    case Shape::Kind::Sphere: return makeSphere(s.radius - d, s.offset);
    case Shape::Kind::Capsule: return makeCapsule(s.radius - d, s.length, s.offset);
    case Shape::Kind::Cylinder: return makeCylinder(s.radius - d, s.length - 2 * d, s.offset);
    case Shape::Kind::Mesh: break;
  }
  return s;
}

Shape randomPrimitive(Rng& rng) {
  switch (rng.uniformInt(0, 3)) {
    case 0: return makeBox(Vec3(rng.uniform(0.05, 0.4), rng.uniform(0.05, 0.4), rng.uniform(0.05, 0.4)));
    case 1: return makeSphere(rng.uniform(0.05, 0.4));
    case 2: return makeCapsule(rng.uniform(0.05, 0.3), rng.uniform(0.0, 0.6));
    default: return makeCylinder(rng.uniform(0.05, 0.3), rng.uniform(0.1, 0.6));
  }
}

Pose randomPose(Rng& rng, double spread) {
  Pose p = Pose::Identity();
  p.linear() = rng.uniformRotation().toRotationMatrix();
  p.translation() = Vec3(rng.uniform(-spread, spread), rng.uniform(-spread, spread), rng.uniform(-spread, spread));
  return p;
}

}  // namespace

TEST(CollisionWorld, BoxBox) {
  CollisionWorld w;
  const GroupId a = w.addGroup({makeBox(Vec3::Constant(0.5))}, "a");
  const GroupId b = w.addGroup({makeBox(Vec3::Constant(0.5))}, "b");
  EXPECT_EQ(w.numGroups(), 2);
  EXPECT_EQ(w.groupName(b), "b");
  w.setPose(b, makePose(Vec3(0.99, 0, 0)));
  EXPECT_TRUE(w.collides(a, b));
  w.setPose(b, makePose(Vec3(1.01, 0, 0)));
  EXPECT_FALSE(w.collides(a, b));
  // Turned 45 degrees, b's edge reaches 0.5 * sqrt(2) towards a.
  w.setPose(b, makePose(Vec3(1.19, 0, 0), 0, 0, kPi / 4));
  EXPECT_TRUE(w.collides(a, b));
  w.setPose(b, makePose(Vec3(1.22, 0, 0), 0, 0, kPi / 4));
  EXPECT_FALSE(w.collides(a, b));
  // Edge against edge: both turned, about different axes.
  w.setPose(a, makePose(Vec3::Zero(), kPi / 4, 0, 0));
  w.setPose(b, makePose(Vec3(0, 0, 1.40), 0, kPi / 4, 0));
  EXPECT_TRUE(w.collides(a, b));
  w.setPose(b, makePose(Vec3(0, 0, 1.43), 0, kPi / 4, 0));
  EXPECT_FALSE(w.collides(a, b));
  EXPECT_TRUE(w.pose(b).translation().isApprox(Vec3(0, 0, 1.43)));
}

TEST(CollisionWorld, CapsuleAgainstMesh) {
  CollisionWorld w;
  w.addStatic(floorGrid(), Pose::Identity(), "floor");
  w.addStatic(boxMesh(Vec3(0.5, 0.5, 0.5)), makePose(Vec3(3, 0, 0.5)), "crate");
  w.finalize();
  EXPECT_EQ(w.staticPolygonCount(), 800u + 12u);
  const GroupId c = w.addGroup({makeCapsule(0.1, 0.6, makePose(Vec3::Zero(), 0, kPi / 2, 0))});  // lying along X
  w.setPose(c, makePose(Vec3(0.3, 0.7, 0.11)));
  EXPECT_FALSE(w.collidesWithEnvironment(c));
  w.setPose(c, makePose(Vec3(0.3, 0.7, 0.09)));
  EXPECT_TRUE(w.collidesWithEnvironment(c));
  // Its rounded end against the crate's side face at x = 2.5: the end reaches x + 0.3 + 0.1.
  w.setPose(c, makePose(Vec3(2.09, 0.2, 0.5)));
  EXPECT_FALSE(w.collidesWithEnvironment(c));
  w.setPose(c, makePose(Vec3(2.11, 0.2, 0.5)));
  EXPECT_TRUE(w.collidesWithEnvironment(c));
  // Over the crate's top edge (y = 0.5, z = 1), capsule along X: distance to the edge is its radius at 45 degrees.
  const double d = 0.1 / std::sqrt(2.0);
  w.setPose(c, makePose(Vec3(3, 0.5 + d - 0.005, 1 + d - 0.005)));
  EXPECT_TRUE(w.collidesWithEnvironment(c));
  w.setPose(c, makePose(Vec3(3, 0.5 + d + 0.005, 1 + d + 0.005)));
  EXPECT_FALSE(w.collidesWithEnvironment(c));
}

TEST(CollisionWorld, ConcaveMeshNotch) {
  auto u = std::make_shared<const TriangleMesh>(uShape());
  const Shape small = makeBox(Vec3::Constant(0.1));
  for (bool asEnvironment : {false, true}) {
    CollisionWorld w;
    GroupId ug = -1;
    if (asEnvironment)
      w.addStatic(*u);
    else
      ug = w.addGroup({makeMeshShape(u)}, "U");
    const GroupId b = w.addGroup({small}, "box");
    auto hit = [&] { return asEnvironment ? w.collidesWithEnvironment(b) : w.collides(ug, b); };

    // In the notch, touching nothing: the bounds overlap but the shapes do not.
    w.setPose(b, makePose(Vec3(0, 0, 0.35)));
    const auto [lo, hi] = u->bounds();
    EXPECT_TRUE((Vec3(0, 0, 0.35).array() > lo.array()).all() && (Vec3(0, 0, 0.35).array() < hi.array()).all());
    EXPECT_FALSE(hit());
    // Against an arm, against the base.
    w.setPose(b, makePose(Vec3(0.31, 0, 0.35)));
    EXPECT_TRUE(hit());
    w.setPose(b, makePose(Vec3(0, 0, 0.19)));
    EXPECT_TRUE(hit());
    w.setPose(b, makePose(Vec3(0, 0, 0.21)));
    EXPECT_FALSE(hit());
    // Turned in the notch: its corners reach 0.1 * sqrt(2) = 0.141 sideways.
    w.setPose(b, makePose(Vec3(0.25, 0, 0.35), 0, kPi / 4, 0));
    EXPECT_FALSE(hit());
    w.setPose(b, makePose(Vec3(0.27, 0, 0.35), 0, kPi / 4, 0));
    EXPECT_TRUE(hit());
  }
}

TEST(CollisionWorld, ConcaveMeshAgainstEnvironmentAndMesh) {
  auto u = std::make_shared<const TriangleMesh>(uShape());
  CollisionWorld w;
  w.addStatic(floorGrid());
  const GroupId ug = w.addGroup({makeMeshShape(u)}, "U");
  w.setPose(ug, makePose(Vec3(0, 0, 0.01)));
  EXPECT_FALSE(w.collidesWithEnvironment(ug));
  w.setPose(ug, makePose(Vec3(0, 0, -0.01)));
  EXPECT_TRUE(w.collidesWithEnvironment(ug));
  // A narrower U upside down, its arms hanging into the notch: touching nothing, then touching the base.
  auto narrow = std::make_shared<const TriangleMesh>(uShape(0.3));
  const GroupId v = w.addGroup({makeMeshShape(narrow)}, "V");
  w.setPose(ug, Pose::Identity());
  w.setPose(v, makePose(Vec3(0, 0, 0.75), kPi, 0, 0));  // arm tips at z = 0.15, the base's top is 0.1
  EXPECT_FALSE(w.collides(ug, v));
  w.setPose(v, makePose(Vec3(0, 0, 0.65), kPi, 0, 0));  // tips at 0.05
  EXPECT_TRUE(w.collides(ug, v));
  w.setPose(v, makePose(Vec3(0.12, 0, 0.75), kPi, 0, 0));  // arm at x 0.32..0.42 meets the arm at 0.4
  EXPECT_TRUE(w.collides(ug, v));
}

TEST(CollisionWorld, ConvexMeshShapeIsSolid) {
  // A closed convex mesh becomes a convex hull: a small box wholly inside it is in contact.
  auto cube = std::make_shared<const TriangleMesh>(boxMesh(Vec3::Constant(0.5)));
  CollisionWorld w;
  const GroupId m = w.addGroup({makeMeshShape(cube)});
  const GroupId s = w.addGroup({makeSphere(0.05)});
  EXPECT_TRUE(w.collides(m, s));
  w.setPose(s, makePose(Vec3(0.54, 0, 0)));
  EXPECT_TRUE(w.collides(m, s));
  w.setPose(s, makePose(Vec3(0.56, 0, 0)));
  EXPECT_FALSE(w.collides(m, s));
}

TEST(CollisionWorld, CylinderThroughGjk) {
  CollisionWorld w;
  const GroupId c = w.addGroup({makeCylinder(0.3, 1.0)});
  const GroupId b = w.addGroup({makeBox(Vec3::Constant(0.1))});
  w.setPose(b, makePose(Vec3(0.39, 0, 0)));
  EXPECT_TRUE(w.collides(c, b));
  w.setPose(b, makePose(Vec3(0.41, 0, 0)));
  EXPECT_FALSE(w.collides(c, b));
  // Off the rim diagonally: a box corner near the round edge between side and top.
  const double k = 0.3 / std::sqrt(2.0);
  w.setPose(b, makePose(Vec3(k + 0.11, k + 0.11, 0)));
  EXPECT_FALSE(w.collides(c, b));
  w.setPose(b, makePose(Vec3(0, 0, 0.59)));
  EXPECT_TRUE(w.collides(c, b));
  w.setPose(b, makePose(Vec3(0, 0, 0.61)));
  EXPECT_FALSE(w.collides(c, b));
  // Against a mesh environment.
  w.addStatic(floorGrid());
  w.setPose(c, makePose(Vec3(0, 0, 0.51)));
  EXPECT_FALSE(w.collidesWithEnvironment(c));
  w.setPose(c, makePose(Vec3(0, 0, 0.49)));
  EXPECT_TRUE(w.collidesWithEnvironment(c));
}

TEST(CollisionWorld, IgnoredPairsDisabledGroupsAndCount) {
  CollisionWorld w;
  w.addStatic(floorGrid());
  const GroupId a = w.addGroup({makeSphere(0.2)}, "a");
  const GroupId b = w.addGroup({makeSphere(0.2)}, "b");
  const GroupId c = w.addGroup({makeCapsule(0.1, 0.5)}, "c");
  w.setPose(a, makePose(Vec3(0, 0, 1)));
  w.setPose(b, makePose(Vec3(0.35, 0, 1)));
  w.setPose(c, makePose(Vec3(5, 0, 1)));
  EXPECT_EQ(w.checkCount(), 0u);
  EXPECT_TRUE(w.collides(a, b));
  EXPECT_EQ(w.checkCount(), 1u);

  w.ignorePair(b, a);
  EXPECT_TRUE(w.pairIgnored(a, b));
  EXPECT_TRUE(w.pairIgnored(b, a));
  EXPECT_FALSE(w.pairIgnored(a, c));
  EXPECT_FALSE(w.collides(a, b));
  EXPECT_FALSE(w.anyCollision({a, b, c}, {}, true));
  EXPECT_FALSE(w.anyCollision({a}, {b, c}));
  EXPECT_EQ(w.checkCount(), 4u);

  w.setPose(c, makePose(Vec3(0, 0, 1)));
  EXPECT_TRUE(w.anyCollision({a}, {b, c}));
  EXPECT_TRUE(w.anyCollision({a, b, c}, {}, true));
  EXPECT_FALSE(w.anyCollision({a, b, c}, {}, false));
  w.setEnabled(c, false);
  EXPECT_FALSE(w.anyCollision({a}, {b, c}));
  EXPECT_FALSE(w.collides(a, c));
  w.setPose(c, makePose(Vec3(0, 0, 0)));
  EXPECT_FALSE(w.collidesWithEnvironment(c));
  w.setEnabled(c, true);
  EXPECT_TRUE(w.collidesWithEnvironment(c));
  EXPECT_TRUE(w.anyCollision({c}, {}));
  EXPECT_EQ(w.checkCount(), 12u);

  w.allContacts();
  EXPECT_EQ(w.checkCount(), 13u);
  w.resetCount();
  EXPECT_EQ(w.checkCount(), 0u);
  EXPECT_THROW(w.setPose(7, Pose::Identity()), Error);
  EXPECT_THROW(w.groupName(-1), Error);
}

TEST(CollisionWorld, PenetrationDepth) {
  CollisionWorld w;
  w.addStatic(boxMesh(Vec3(5, 5, 0.5)), makePose(Vec3(0, 0, -0.5)));  // slab, top at z = 0
  const GroupId a = w.addGroup({makeBox(Vec3::Constant(0.5))}, "a");
  const GroupId b = w.addGroup({makeBox(Vec3::Constant(0.5))}, "b");
  const GroupId s = w.addGroup({makeSphere(0.5)}, "s");
  const GroupId c = w.addGroup({makeCapsule(0.2, 1.0, makePose(Vec3::Zero(), kPi / 2, 0, 0))}, "c");
  w.setPose(a, makePose(Vec3(0, 0, 2)));
  w.setPose(b, makePose(Vec3(0.9, 0.2, 2.1)));   // 0.1 into a along x
  w.setPose(s, makePose(Vec3(-3, 0, 0.4)));      // 0.1 into the slab
  w.setPose(c, makePose(Vec3(3, 0, 0.15)));      // lying along Y, 0.05 into the slab

  const std::vector<Contact> contacts = w.allContacts();
  ASSERT_EQ(contacts.size(), 3u);
  for (const Contact& k : contacts) {
    if (k.a == a) {
      EXPECT_EQ(k.b, b);
      EXPECT_NEAR(k.depth, 0.1, 0.005);
      EXPECT_NEAR(k.point.x(), 0.45, 0.06);
    } else if (k.a == s) {
      EXPECT_EQ(k.b, CollisionWorld::kEnvironment);
      EXPECT_NEAR(k.depth, 0.1, 0.005);
      EXPECT_NEAR(k.point.x(), -3, 0.01);
    } else {
      EXPECT_EQ(k.a, c);
      EXPECT_EQ(k.b, CollisionWorld::kEnvironment);
      EXPECT_NEAR(k.depth, 0.05, 0.005);
    }
  }
  EXPECT_EQ(w.allContacts(0.07).size(), 2u);  // the capsule's 0.05 is not deeper than 0.07
  EXPECT_TRUE(w.allContacts(0.2).empty());
  w.ignorePair(a, b);
  w.setEnabled(s, false);
  EXPECT_EQ(w.allContacts().size(), 1u);
}

TEST(CollisionWorld, ConcaveMeshContactsThroughGImpact) {
  auto u = std::make_shared<const TriangleMesh>(uShape());
  CollisionWorld w;
  w.addStatic(floorGrid());
  const GroupId ug = w.addGroup({makeMeshShape(u)}, "U");
  const GroupId b = w.addGroup({makeBox(Vec3::Constant(0.1))}, "box");
  w.setPose(ug, makePose(Vec3(0, 0, 0.02)));
  w.setPose(b, makePose(Vec3(0, 0, 0.37)));
  EXPECT_TRUE(w.allContacts().empty());
  w.setPose(ug, makePose(Vec3(0, 0, -0.03)));  // sunk 3 cm into the floor
  w.setPose(b, makePose(Vec3(0.33, 0, 0.37)));  // 3 cm into an arm
  const std::vector<Contact> contacts = w.allContacts();
  bool floor = false, arm = false;
  for (const Contact& k : contacts) {
    if (k.a == ug && k.b == CollisionWorld::kEnvironment) floor = true;
    if (k.a == ug && k.b == b) arm = true;
  }
  EXPECT_TRUE(floor);
  EXPECT_TRUE(arm);
}

// The exact boolean tests against Bullet's own algorithms: shapes shrunk by 3 mm that still touch must have a
// Bullet contact; shapes grown by 3 mm that do not touch must have none.
TEST(CollisionWorld, BooleanAgreesWithBullet) {
  Rng rng(11);
  const double d = 0.003;
  TriangleMesh env = torusMesh(0.8, 0.2, 24, 12);
  env.append(sphereMesh(0.4, 16, 8), makePose(Vec3(0.6, 0.6, 0.3)));
  int touching = 0, apart = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Shape sa = randomPrimitive(rng), sb = randomPrimitive(rng);
    const Pose pa = randomPose(rng, 0.5), pb = randomPose(rng, 0.5);
    auto query = [&](double delta, bool& pair, bool& withEnv) {
      CollisionWorld w;
      w.addStatic(env);
      const GroupId a = w.addGroup({shrunk(sa, delta)});
      const GroupId b = w.addGroup({shrunk(sb, delta)});
      w.setPose(a, pa);
      w.setPose(b, pb);
      pair = w.collides(a, b);
      withEnv = w.collidesWithEnvironment(a);
      bool bulletPair = false, bulletEnv = false;
      for (const Contact& c : w.allContacts()) {
        if (c.a == a && c.b == b) bulletPair = true;
        if (c.a == a && c.b == CollisionWorld::kEnvironment) bulletEnv = true;
      }
      return std::pair{bulletPair, bulletEnv};
    };
    bool pIn, eIn, p, e, pOut, eOut;
    query(d, pIn, eIn);
    const auto [bulletPair, bulletEnv] = query(0, p, e);
    query(-d, pOut, eOut);
    // Monotonic in size.
    EXPECT_TRUE(!pIn || p) << trial;
    EXPECT_TRUE(!p || pOut) << trial;
    EXPECT_TRUE(!eIn || e) << trial;
    EXPECT_TRUE(!e || eOut) << trial;
    // Agreement with Bullet away from the boundary.
    const std::string what =
        "trial " + std::to_string(trial) + " " + shapeKindName(sa.kind) + "/" + shapeKindName(sb.kind);
    if (pIn) {
      EXPECT_TRUE(bulletPair) << what;
    }
    if (!pOut) {
      EXPECT_FALSE(bulletPair) << what;
    }
    if (eIn) {
      EXPECT_TRUE(bulletEnv) << what;
    }
    if (!eOut) {
      EXPECT_FALSE(bulletEnv) << what;
    }
    touching += p;
    apart += !p;
  }
  EXPECT_GT(touching, 50);  // both outcomes well represented
  EXPECT_GT(apart, 50);
}

TEST(CollisionWorld, RebuildsAfterMoreStatic) {
  CollisionWorld w;
  const GroupId s = w.addGroup({makeSphere(0.1)});
  EXPECT_FALSE(w.collidesWithEnvironment(s));  // no environment yet
  w.addStatic(boxMesh(Vec3::Constant(0.5)), makePose(Vec3(5, 0, 0)));
  w.finalize();
  EXPECT_FALSE(w.collidesWithEnvironment(s));
  w.addStatic(boxMesh(Vec3::Constant(0.5)));
  EXPECT_FALSE(w.collidesWithEnvironment(s));  // a sphere inside a closed box touches no triangle
  w.setPose(s, makePose(Vec3(0.55, 0, 0)));
  EXPECT_TRUE(w.collidesWithEnvironment(s));
  w.setPose(s, makePose(Vec3(4.45, 0, 0)));
  EXPECT_TRUE(w.collidesWithEnvironment(s));
  EXPECT_EQ(w.staticPolygonCount(), 24u);
}

TEST(CollisionWorld, SharedEnvironmentAnswersAsItsOwn) {
  // The animation's world borrows the planner's BVH: every answer against the environment must be the same as
  // with a copy of its own, contacts included, and the lender keeps working.
  CollisionWorld lender, own, borrower;
  for (CollisionWorld* w : {&lender, &own}) {
    w->addStatic(uShape(), makePose(Vec3(0, 0, 0)));
    w->addStatic(floorGrid(), makePose(Vec3(0, 0, -0.01)));
  }
  const GroupId l = lender.addGroup({makeSphere(0.3)});
  borrower.shareEnvironment(lender);
  EXPECT_EQ(borrower.staticPolygonCount(), lender.staticPolygonCount());
  EXPECT_THROW(borrower.addStatic(boxMesh(Vec3::Constant(0.5))), Error);
  CollisionWorld again;
  again.addStatic(boxMesh(Vec3::Constant(0.5)));
  EXPECT_THROW(again.shareEnvironment(lender), Error);  // it has an environment of its own
  Rng rng(7);
  int hits = 0;
  for (int i = 0; i < 300; ++i) {
    const Shape shape = randomPrimitive(rng);
    const GroupId a = own.addGroup({shape}), b = borrower.addGroup({shape});
    const Pose pose = randomPose(rng, 0.8);
    own.setPose(a, pose);
    borrower.setPose(b, pose);
    const bool hit = own.collidesWithEnvironment(a);
    ASSERT_EQ(borrower.collidesWithEnvironment(b), hit) << "sample " << i;
    hits += hit;
    own.setEnabled(a, false);
    borrower.setEnabled(b, false);
  }
  EXPECT_GT(hits, 30);
  EXPECT_LT(hits, 270);
  const GroupId a = own.addGroup({makeSphere(0.2)}), b = borrower.addGroup({makeSphere(0.2)});
  own.setPose(a, makePose(Vec3(0, 0, 0.15)));
  borrower.setPose(b, makePose(Vec3(0, 0, 0.15)));  // 0.05 into the U's base bar
  const std::vector<Contact> mine = own.allContacts(), lent = borrower.allContacts();
  ASSERT_EQ(mine.size(), 1u);
  ASSERT_EQ(lent.size(), 1u);
  EXPECT_EQ(lent[0].b, CollisionWorld::kEnvironment);
  EXPECT_NEAR(lent[0].depth, mine[0].depth, 1e-12);
  lender.setPose(l, makePose(Vec3(0, 0, 0.2)));
  EXPECT_TRUE(lender.collidesWithEnvironment(l));
}

TEST(CollisionWorld, GroupsAgainstTheEnvironmentTogetherAnswerAsEachAlone) {
  // anyCollision walks the BVH once for several groups' common box: a cluster of small bodies (an arm) finds few
  // triangles there, a spread one (a body on a fine floor) too many and falls back to one walk per group.
  CollisionWorld w;
  w.addStatic(floorGrid(60), makePose(Vec3(0, 0, -0.01)));
  w.addStatic(uShape(), makePose(Vec3(0.5, 0.3, 0)));
  Rng rng(11);
  std::vector<GroupId> all;
  for (int i = 0; i < 6; ++i) all.push_back(w.addGroup({randomPrimitive(rng)}));
  all.push_back(w.addGroup({makeBox(Vec3::Constant(0.05), makePose(Vec3(0.2, 0, 0))), makeSphere(0.04)}));
  int hits = 0;
  for (int i = 0; i < 400; ++i) {
    const double spread = i % 2 ? 0.25 : 1.5;  // clustered, or spread over many floor triangles
    const Vec3 centre(rng.uniform(-1, 1.5), rng.uniform(-1, 1), rng.uniform(0, 0.7));
    for (GroupId g : all) {
      Pose p = randomPose(rng, spread);
      p.translation() += centre;
      w.setPose(g, p);
      w.setEnabled(g, rng.uniform() > 0.15);
    }
    bool each = false;
    for (GroupId g : all) each = w.collidesWithEnvironment(g) || each;
    ASSERT_EQ(w.anyCollision(all, {}, false, true), each) << "sample " << i;
    hits += each;
  }
  EXPECT_GT(hits, 40);
  EXPECT_LT(hits, 360);
}

TEST(CollisionWorld, ManyPartGroupAnswersAsItsPartsDo) {
  // A group of many parts (a piano of boxes) is placed lazily: only when its box meets something, and against
  // a smaller group only the parts near it. The answers must be those of its parts asked one by one.
  Rng rng(23);
  TriangleMesh env = floorGrid(8);
  env.append(sphereMesh(0.5, 16, 8), makePose(Vec3(1, 0, 0.8)));
  std::vector<Shape> parts;
  for (int i = 0; i < 40; ++i) {
    Shape s = randomPrimitive(rng);
    s.offset = makePose(Vec3(rng.uniform(-0.8, 0.8), rng.uniform(-0.4, 0.4), rng.uniform(-0.2, 0.2)));
    parts.push_back(s);
  }
  CollisionWorld w;
  w.addStatic(env);
  const GroupId many = w.addGroup(parts);
  const GroupId other = w.addGroup({makeBox(Vec3(0.2, 0.2, 0.5))});
  CollisionWorld ref;
  ref.addStatic(env);
  std::vector<GroupId> single;
  for (const Shape& s : parts) single.push_back(ref.addGroup({s}));
  const GroupId refOther = ref.addGroup({makeBox(Vec3(0.2, 0.2, 0.5))});
  int hitsEnv = 0, hitsPair = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Pose pm = randomPose(rng, 1.5), po = randomPose(rng, 1.5);
    w.setPose(many, pm);
    w.setPose(other, po);
    ref.setPose(refOther, po);
    bool env1 = false, pair1 = false;
    for (GroupId g : single) {
      ref.setPose(g, pm);
      env1 = env1 || ref.collidesWithEnvironment(g);
      pair1 = pair1 || ref.collides(g, refOther);
    }
    // Both orders of the pair query, and the environment query before and after the group was placed.
    EXPECT_EQ(w.collides(other, many), pair1) << trial;
    EXPECT_EQ(w.collidesWithEnvironment(many), env1) << trial;
    EXPECT_EQ(w.collides(many, other), pair1) << trial;
    hitsEnv += env1;
    hitsPair += pair1;
  }
  EXPECT_GT(hitsEnv, 30);
  EXPECT_GT(hitsPair, 30);
  EXPECT_LT(hitsPair, 270);
}
