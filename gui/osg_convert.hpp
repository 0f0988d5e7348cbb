#pragma once
// Porter core geometry to OpenSceneGraph. The only conversion point between Eigen and OSG types.
#include <osg/Geometry>
#include <osg/Matrixd>
#include <osg/Vec3d>
#include <osg/Vec4>
#include <osg/ref_ptr>

#include "core/math.hpp"
#include "core/mesh.hpp"

namespace porter::gui {

/// Flat-shaded geometry of `mesh`: three vertices per triangle, each carrying the triangle's normal, one colour
/// (RGBA in [0, 1]; alpha < 1 turns on blending) for the whole mesh. Degenerate triangles get the normal +Z.
/// Throws porter::Error when a triangle refers to a vertex that does not exist.
osg::ref_ptr<osg::Geometry> toGeometry(const porter::TriangleMesh& mesh, const osg::Vec4& colour);

/// The same rigid transform in OSG's convention (row vectors: p_world = p_local * M).
osg::Matrixd toMatrix(const porter::Pose& pose);

inline osg::Vec3d toVec3(const porter::Vec3& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace porter::gui
