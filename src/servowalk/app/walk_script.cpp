#include "servowalk/app/walk_script.hpp"

namespace servowalk::app {

int WalkScript::segmentAt(double t) const {
  double begin = walk_.start;
  for (int i = 0; i < static_cast<int>(walk_.segments.size()); ++i) {
    const double end = begin + walk_.segments[i].duration;
    if (t >= begin && t < end) {
      return i;
    }
    begin = end;
  }
  return -1;
}

double WalkScript::segmentStart(int i) const {
  double begin = walk_.start;
  for (int k = 0; k < i; ++k) {
    begin += walk_.segments[k].duration;
  }
  return begin;
}

Eigen::Vector3d WalkScript::velocityAt(double t) const {
  const int i = segmentAt(t);
  return i < 0 ? Eigen::Vector3d::Zero() : walk_.segments[i].velocity;
}

Eigen::Vector3d WalkScript::pushAt(double t) const {
  if (walk_.push && t >= walk_.push->start && t < walk_.push->start + walk_.push->duration) {
    return walk_.push->force_world;
  }
  return Eigen::Vector3d::Zero();
}

}  // namespace servowalk::app
