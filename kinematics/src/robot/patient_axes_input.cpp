#include "arcid/kinematics/robot/patient_axes_input.hpp"

#include <Eigen/LU>
#include <stdexcept>

namespace arcid {

std::string rigid_transform_error(const Eigen::Matrix4d& m) {
  if (!m.allFinite()) return "it holds a non-finite entry";
  if (!m.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1))) return "its last row is not (0, 0, 0, 1)";
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  if ((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-9) {
    return "its rotation block is not orthonormal (to 1e-9)";
  }
  if (r.determinant() < 0.0) return "its rotation block is a reflection (determinant -1)";
  return {};
}

PatientAxes patient_axes_in_sole_frame(const MeasuredPatientAxes& measured) {
  const int frames = (measured.sole_T_input ? 1 : 0) + (measured.landmarks ? 1 : 0) +
                     (measured.in_sole_frame ? 1 : 0);
  if (frames == 0) {
    throw std::invalid_argument(
        "the axes are in the digitizer's frame, not the sole frame: give the sole frame as "
        "\"sole_T_input\" (4x4 rows) or the sole landmarks \"heel\", \"toe\", \"medial\"");
  }
  if (frames > 1) {
    throw std::invalid_argument(
        "the sole frame is given twice: use one of sole_T_input, the landmarks, or axes in the "
        "sole frame");
  }
  Transform3 sole_T_input = Transform3::Identity();
  if (measured.sole_T_input) {
    const std::string error = rigid_transform_error(*measured.sole_T_input);
    if (!error.empty()) {
      throw std::invalid_argument("sole_T_input is not a rigid transform: " + error);
    }
    sole_T_input.matrix() = *measured.sole_T_input;
  } else if (measured.landmarks) {
    const SoleLandmarks& l = *measured.landmarks;
    const auto frame = sole_frame_from_landmarks(l.heel, l.toe, l.medial);
    if (!frame) {
      throw std::invalid_argument("the sole landmarks are non-finite, coincident or collinear");
    }
    sole_T_input = *frame;
  }
  const double scale = metres_per(measured.unit);
  PatientAxes p = measured.axes;
  for (Axis3* a : {&p.uaj, &p.stj}) {
    a->point = sole_T_input * a->point * scale;
    a->direction = sole_T_input.linear() * a->direction;
  }
  return p;
}

}  // namespace arcid
