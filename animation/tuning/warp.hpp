#pragma once
// The collision-driven warping of §5.3, shared by both tuning methods: a block of frames is blended from the
// original motion (alpha = 0) towards a modified one (alpha = 1), alpha chosen per frame by the collision checker
// as small as still collision-free, then spread over the neighbouring frames so that it never changes faster
// than the joint-speed bound allows (the chain leaves and regains its posture smoothly, no jumps).
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace porter::animation::tuning {

namespace magic {
constexpr int kAlphaSteps = 16;      ///< coarse scan of alpha in [0, 1] before bisection
constexpr int kAlphaBisections = 3;  ///< refinement of the first collision-free alpha: 1/128
constexpr double kAlphaMargin = 1.0 / 32;  ///< pushed past the contact when that stays free (clearance)
constexpr int kWarpPasses = 8;       ///< rounds of "check the spread profile, raise where it collides"
constexpr int kHardFramesKept = 4;   ///< failure frames a warp examines first
constexpr int kDominanceEvery = 8;   ///< block frames examined between two looks at the cost so far
}  // namespace magic

struct WarpProblem {
  int numFrames = 0;
  int first = 0, last = 0;  ///< the colliding block, inclusive
  /// True when frame k is acceptable at blend alpha in (0, 1] (places the world and asks the checker).
  std::function<bool(int k, double alpha)> feasible;
  /// Largest |alpha(k+1) - alpha(k)| (> 0) between frame k and k+1.
  std::function<double(int k)> slope;
  /// The first / last frame of the animation must keep alpha = 0 (the object's start and goal poses).
  bool pinStart = false, pinEnd = false;
  /// Frames of the block with no acceptable alpha are left as they are (another method will take them) instead
  /// of failing the warp, up to this fraction of the block's frames; 0: every frame must be cleared.
  double maxUnsolvedFraction = 0;
  /// Case 1 of §5.3 taken literally: reject the candidate unless the modified block itself (alpha = 1) is
  /// acceptable on every frame it must clear. Cheap (one check a frame); off where a candidate too far to close
  /// its loops at alpha = 1 may still clear the block part-way (the spine, the arms re-closed above it).
  bool requireFullBlend = true;
  /// Frames outside the block that may stay colliding under the spread profile (the other half of a block split
  /// in two, tuned next); empty: none.
  std::function<bool(int k)> mayStayColliding;
  /// Frames to examine before the others, most recent failure first (rememberFailure): where the last candidates
  /// failed, the next one most likely fails too. Every frame's answer is its own, so the order changes nothing
  /// but how soon a failing candidate is given up (and which of its bad frames is reported).
  std::vector<int> hardFrames;
  /// What the caller minimises over candidates for a profile (size numFrames) with that many frames left
  /// unsolved; it must not decrease when an alpha or the count grows. A warp whose profile so far already
  /// costs giveUpAt can only end dearer: it stops, not ok, with `dominated` (the cheapest candidate is kept
  /// either way). Empty: never.
  std::function<double(const std::vector<double>& alpha, int numUnsolved)> cost;
  double giveUpAt = std::numeric_limits<double>::infinity();
};

struct WarpResult {
  bool ok = false;
  std::vector<double> alpha;  ///< size numFrames; 0 outside [lo, hi]
  int lo = -1, hi = -1;       ///< frames with alpha > 0
  int badFrame = -1;          ///< on failure: a frame with no acceptable alpha
  std::vector<bool> unsolved;  ///< size numFrames: block frames left colliding (maxUnsolvedFraction > 0)
  int numUnsolved = 0;
  bool dominated = false;  ///< given up as dearer than WarpProblem::giveUpAt (badFrame -1)
};

/// What one tuning method did with one block.
struct BlockOutcome {
  bool ok = false;
  int firstChanged = -1, lastChanged = -1;  ///< frames written (the block and its ramps), inclusive
  int badFrame = -1;                        ///< on failure: a frame no candidate could clear
  int attempts = 0;                         ///< random candidates drawn
  std::string reason;
};

/// Puts w's bad frame (when it failed) first in p.hardFrames, keeping the few most recent.
void rememberFailure(WarpProblem& p, const WarpResult& w);

/// Smallest acceptable alpha in [from, 1] at frame k, or a negative value when there is none.
double minFeasibleAlpha(const WarpProblem& p, int k, double from);

/// The contact between grid point prev (colliding) and a (free) at frame k, bisected (and pushed past by the
/// margin when that stays free).
double refineAlpha(const WarpProblem& p, int k, double prev, double a);

/// minFeasibleAlpha(p, k, 0) started from `hint` in (0, 1], the neighbouring frame's answer: the grid is walked
/// down from there to the first free point of its run, or up when the hint collides. The same answer wherever
/// a larger blend is never less free than a smaller one (moving on away from the obstacle), in a few checks
/// where the scan from 0 takes up to 16.
double minFeasibleAlphaNear(const WarpProblem& p, int k, double hint);

/// The smallest profile >= req that respects the slopes (two-pass max-plus spreading; exact on a line).
std::vector<double> spreadProfile(const std::vector<double>& req, const std::function<double(int)>& slope);

/// Solves the warp: per-frame smallest collision-free alpha over the block, spread, every touched frame checked
/// and raised where the spread profile collides, until the whole profile is acceptable.
WarpResult solveWarp(const WarpProblem& p);

}  // namespace porter::animation::tuning
