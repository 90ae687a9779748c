#include "symmetric_axis.hpp"

#include <Eigen/SVD>

namespace arcid::detail {

SymmetricAxis solve_symmetric_axis(const std::vector<SegmentPair>& frames) {
  SymmetricAxis out;
  const auto K = static_cast<Eigen::Index>(frames.size());
  Eigen::MatrixXd A(3 * K, 6);
  Eigen::VectorXd b(3 * K);
  for (Eigen::Index k = 0; k < K; ++k) {
    A.block<3, 3>(3 * k, 0) = frames[k].first.R;
    A.block<3, 3>(3 * k, 3) = -frames[k].second.R;
    b.segment<3>(3 * k) = frames[k].second.t - frames[k].first.t;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  if (!(s[4] > 1e-10 * s[0])) {
    out.summary = fit_failure(FitStatus::degenerate_input, "no rotation between the segments");
    return out;
  }
  const Eigen::VectorXd null = svd.matrixV().col(5);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(6);
  for (int i = 0; i < 5; ++i) {
    x += svd.matrixV().col(i) * (svd.matrixU().col(i).dot(b) / s[i]);
  }
  out.first = {x.head<3>(), null.head<3>().normalized()};
  out.second = {x.tail<3>(), null.tail<3>().normalized()};
  out.hinge_index = s[5] / s[0];
  out.summary = fit_success("closed form (SVD)", 0, (A * x - b).squaredNorm());
  return out;
}

}  // namespace arcid::detail
