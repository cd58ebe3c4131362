// Conversions between Eigen (the project's types) and Bullet's (double precision build).
#pragma once

#include <LinearMath/btTransform.h>

#include <Eigen/Geometry>

namespace solobench::sim {

inline btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
inline btQuaternion ToBt(const Eigen::Quaterniond& q) {
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}
inline btTransform ToBt(const Eigen::Isometry3d& X) {
  return btTransform(ToBt(Eigen::Quaterniond(X.linear())), ToBt(Eigen::Vector3d(X.translation())));
}
inline Eigen::Vector3d ToEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
inline Eigen::Quaterniond ToEigen(const btQuaternion& q) {
  return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z());
}
inline Eigen::Isometry3d ToEigen(const btTransform& t) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = ToEigen(t.getRotation()).normalized().toRotationMatrix();
  X.translation() = ToEigen(t.getOrigin());
  return X;
}

}  // namespace solobench::sim
