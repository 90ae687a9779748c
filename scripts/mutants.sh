#!/usr/bin/env bash
# Mutation testing (on demand, not in CI). Each mutant of the catalogue below changes one line of
# one file — an operator, a constant, a dropped term, a swapped index, an inverted condition — in
# a scratch copy of the committed tree (build-mutants/src, from `git archive HEAD`: the worktree
# is never touched). The scratch copy is built once (ccache makes that cheap after a build of the
# same commit), then per mutant: apply, rebuild the named target incrementally, run the named
# CTest subset, restore. A mutant is
#   killed     the tests fail (or time out),
#   survived   the tests pass: a gap in the suite, unless docs/testing.md explains it as equivalent,
#   stillborn  it does not compile (a catalogue error: fix the mutant).
# Usage: scripts/mutants.sh [--list] [ID ...]   (no IDs: the whole catalogue; IDs run in the
# order given)
# Environment: ARCID_MUTANTS_DIR (default build-mutants), ARCID_MUTANTS_JOBS (default 2).
set -euo pipefail
cd "$(dirname "$0")/.."
root="$PWD"

# id <TAB> file <TAB> build target <TAB> ctest regex <TAB> original text <TAB> mutated text.
# The original text must occur exactly once in the file. Descriptions are the ids.
catalogue() {
  cat <<'CATALOGUE'
design-sign-change-or	kinematics/src/robot/design.cpp	test_kinematics_robot	^RobotDesign\.	setting.sign_change = (positive && negative)	setting.sign_change = (positive || negative)
design-seed-force-sqrt2	kinematics/src/robot/design.cpp	test_kinematics_robot	^RobotDesign\.	r.ankle_torque / c.a_omega_max / std::numbers::sqrt2	r.ankle_torque / c.a_omega_max * std::numbers::sqrt2
design-leg-min-from-max	kinematics/src/robot/design.cpp	test_kinematics_robot	^RobotDesign\.	if (s.leg_lengths.minCoeff() < c.leg_length.lo) {	if (s.leg_lengths.maxCoeff() < c.leg_length.lo) {
design-constrained-speed-seed	kinematics/src/robot/design.cpp	test_kinematics_robot	^RobotDesign\.	c.speed_ratio_max = std::max(c.speed_ratio_max, cb.speed_ratio_max);	c.speed_ratio_max = std::max(c.speed_ratio_max, seed.a_omega_max);
design-force-ignores-singular	kinematics/src/robot/design.cpp	test_kinematics_robot	^RobotDesign\.	c.singular_inside_workspace ? kInf : c.grid_max_actuator_force	c.grid_max_actuator_force
trajectory-omega-uaj-only	kinematics/src/robot/trajectory.cpp	test_kinematics_robot	^RobotTrajectory\.	(state.passive_twists.bottomRows<3>() * qdot).norm()	(state.passive_twists.bottomRows<3>().col(0) * qdot(0)).norm()
trajectory-too-fast-2x-bound	kinematics/src/robot/trajectory.cpp	test_kinematics_robot	^RobotTrajectory\.	if (out.peak_angular_velocity > r.angular_velocity) {	if (out.peak_angular_velocity > 2.0 * r.angular_velocity) {
trajectory-leg-speed-signed	kinematics/src/robot/trajectory.cpp	test_kinematics_robot	^RobotTrajectory\.	std::max(out.peak_leg_speed, s.leg_velocities.cwiseAbs().maxCoeff())	std::max(out.peak_leg_speed, s.leg_velocities.maxCoeff())
trajectory-rate-no-2pi	kinematics/src/robot/trajectory.cpp	test_kinematics_robot	^RobotTrajectory\.	const double w = 2 * std::numbers::pi * s.frequency_hz;	const double w = std::numbers::pi * s.frequency_hz;
jacobian-force-row-norm	kinematics/src/robot/jacobian.cpp	test_kinematics_robot	^Robot(Design|Jacobian|Trajectory)\.	b.force_per_torque_max = std::max(inv.col(0).norm(), inv.col(1).norm());	b.force_per_torque_max = std::max(inv.row(0).norm(), inv.row(1).norm());
jacobian-speed-min-max-swap	kinematics/src/robot/jacobian.cpp	test_kinematics_robot	^Robot(Design|Jacobian)\.	b.speed_ratio_max = std::sqrt(std::max(0.0, gen.eigenvalues()(1)));	b.speed_ratio_max = std::sqrt(std::max(0.0, gen.eigenvalues()(0)));
table3-stj-deviation-offset	kinematics/src/ankle/workspace.cpp	test_kinematics	^AnkleWorkspace\.	std::atan2(v.z(), v.y()) + offsets[3] * kRadiansPerDegree	std::atan2(v.z(), v.y()) + offsets[2] * kRadiansPerDegree
table3-degrees-as-radians	kinematics/src/ankle/workspace.cpp	test_kinematics	^AnkleWorkspace\.	std::atan2(v.z(), v.y()) + offsets[3] * kRadiansPerDegree	std::atan2(v.z(), v.y()) + offsets[3]
table3-uaj-rotation-sd	kinematics/src/ankle/workspace.cpp	test_kinematics	^AnkleWorkspace\.	return AnkleUncertainty{4.0 * k, 7.0 * k, 9.0 * k, 11.0 * k};	return AnkleUncertainty{4.0 * k, 6.0 * k, 9.0 * k, 11.0 * k};
table-axes-x-sign	kinematics/src/ankle/workspace.cpp	test_kinematics	^AnkleWorkspace\.	return {-d.y(), d.z(), -d.x()};	return {d.y(), d.z(), -d.x()};
rpy-yaw-swapped	kinematics/src/rotation.cpp	test_kinematics	^(RollPitchYaw|AnkleModel)\.	rpy.yaw = std::atan2(R(1, 0), R(0, 0));	rpy.yaw = std::atan2(R(0, 1), R(0, 0));
axis-direction-sd-entry	fitters/src/two_axis_identification.cpp	test_fitters_axis	^(IdentifyTwoAxes|EstimateAxis)\.	std::sqrt(est.covariance(3, 3) + est.covariance(4, 4))	std::sqrt(est.covariance(2, 2) + est.covariance(3, 3))
axis-point-sd-no-root	fitters/src/two_axis_identification.cpp	test_fitters_axis	^(IdentifyTwoAxes|EstimateAxis)\.	est.point_sd = std::sqrt(est.covariance.topLeftCorner<3, 3>().trace());	est.point_sd = est.covariance.topLeftCorner<3, 3>().trace();
axis-sigma-dof	fitters/src/two_axis_identification.cpp	test_fitters_axis	^(IdentifyTwoAxes|EstimateAxis)\.	const Eigen::Index dof = 2 * points.cols() - 6;	const Eigen::Index dof = points.cols() - 6;
axis-sign-rule-inverted	fitters/src/two_axis_identification.cpp	test_fitters_axis	^(AxisFromCircle|IdentifyTwoAxes)\.	if (turn < 0.0) axis.direction = -axis.direction;	if (turn > 0.0) axis.direction = -axis.direction;
hyper-constraint-4mz	fitters/src/circle2/hyper.cpp	test_fitters_circle2	^(Registry/Circle2Methods|Circle2Statistics|Circle2Identities|Circle2SvdReference)\.	N << 8.0 * Mz, 0, 0, 2,	N << 4.0 * Mz, 0, 0, 2,
pratt-constraint-sign	fitters/src/circle2/pratt.cpp	test_fitters_circle2	^(Registry/Circle2Methods|Circle2Statistics|Circle2Identities|Circle2SvdReference)\.	-2, 0, 0, 0;	2, 0, 0, 0;
moments-centre-sign	fitters/src/circle2/algebraic_moments.cpp	test_fitters_circle2	^(Registry/Circle2Methods|Circle2Identities|Circle2SvdReference)\.	const double Nu = b * (f - eta) - e * c,	const double Nu = b * (f - eta) + e * c,
moments-radius-drops-mz	fitters/src/circle2/algebraic_moments.cpp	test_fitters_circle2	^(Registry/Circle2Methods|Circle2Identities|Circle2SvdReference)\.	const double r2 = cu * cu + cv * cv + Mz + constraint.gamma * eta;	const double r2 = cu * cu + cv * cv + constraint.gamma * eta;
hyper-moment-gamma-sign	fitters/src/circle2/algebraic_moments.hpp	test_fitters_circle2	^(Registry/Circle2Methods|Circle2Statistics|Circle2Identities|Circle2SvdReference)\.	kHyperConstraint{4, 4, -2, true};	kHyperConstraint{4, 4, 2, true};
taubin-smallest-vector	fitters/src/circle2/taubin.cpp	test_fitters_circle2	^(Registry/Circle2Methods|Circle2Statistics|Circle2Identities|Circle2SvdReference)\.	const Eigen::Vector3d w = svd.matrixV().col(2);	const Eigen::Vector3d w = svd.matrixV().col(1);
plane-svd-normal-column	fitters/src/plane/svd.cpp	test_fitters_fit3d	^(Registry/PlaneMethods|Registry/Fit3dCombinations|PlaneIdentification|Fit3dRegistry|PlaneSvdRoutes)\.	k.abcd << cloud.left.col(2), 0.0;	k.abcd << cloud.left.col(1), 0.0;
plane-scatter-normal-column	fitters/src/plane/svd.cpp	test_fitters_fit3d	^(Registry/PlaneMethods|PlaneIdentification|Fit3dRegistry|PlaneSvdRoutes)\.	k.abcd << eig.eigenvectors().col(0), 0.0;	k.abcd << eig.eigenvectors().col(1), 0.0;
observability-o4-square	fitters/src/observability.cpp	test_fitters_fit3d	^(AnalyzeJacobian|Jacobians|PoseSelection)\.	out.o4 = sigma_p * sigma_p / sigma1;	out.o4 = sigma_p / sigma1;
observability-o5-harmonic	fitters/src/observability.cpp	test_fitters_fit3d	^(AnalyzeJacobian|Jacobians|PoseSelection)\.	out.o5 = 1.0 / nonzero.cwiseInverse().sum();	out.o5 = 1.0 / nonzero.sum();
core-residual-radius-sign	core/src/residuals.cpp	test_core	^Residuals\.	.colwise().norm().transpose().array() - circle.radius;	.colwise().norm().transpose().array() + circle.radius;
core-rms-mean	core/src/residuals.cpp	test_core	^Residuals\.	return std::sqrt(residuals.squaredNorm() / static_cast<double>(residuals.size()));	return std::sqrt(residuals.squaredNorm() / static_cast<double>(residuals.size() - 1));
core-angle-between-lines-abs	core/src/lines.cpp	test_core	^(AngleBetweenLines|CommonNormal|DhFromLines)\.	return std::atan2(u.cross(v).norm(), std::abs(u.dot(v)));	return std::atan2(u.cross(v).norm(), u.dot(v));
core-common-normal-foot	core/src/lines.cpp	test_core	^(AngleBetweenLines|CommonNormal|DhFromLines)\.	const double t = (b * d - e) / denom;	const double t = (b * d + e) / denom;
stats-se-mean-dof	experiments/src/stats.cpp	test_experiments	^(Stats|Summarize|SummaryColumns)\.	s.se_mean = n > 1 ? std::sqrt(dev_sq / (dn - 1.0) / dn) : nan;	s.se_mean = n > 1 ? std::sqrt(dev_sq / dn / dn) : nan;
stats-rms-mean	experiments/src/stats.cpp	test_experiments	^(Stats|Summarize|SummaryColumns)\.	s.rms = std::sqrt(sum_sq / dn);	s.rms = std::sqrt(sum_sq / (dn - 1.0));
stats-chi2-median-3	experiments/src/stats.cpp	test_experiments	^(Stats|Summarize|SummaryColumns)\.	return 2.365974;	return 2.5;
summary-q-mean-no-dof	experiments/src/runner.cpp	test_experiments	^(Summarize|SummaryColumns|Runner)\.	t.add(q.mean / study.q_dof()).add(q.se_mean / study.q_dof());	t.add(q.mean).add(q.se_mean / study.q_dof());
summary-se-q-mean-no-dof	experiments/src/runner.cpp	test_experiments	^(Summarize|SummaryColumns|Runner)\.	t.add(q.mean / study.q_dof()).add(q.se_mean / study.q_dof());	t.add(q.mean / study.q_dof()).add(q.se_mean);
summary-mse-kcr-parameter-0	experiments/src/runner.cpp	test_experiments	^(Summarize|SummaryColumns|Runner)\.	t.add(pick(r.kcr_ratio[k]).mean).add(pick(r.kcr_ratio[k]).se_mean);	t.add(pick(r.kcr_ratio[0]).mean).add(pick(r.kcr_ratio[k]).se_mean);
summary-rmse-is-median	experiments/src/runner.cpp	test_experiments	^(Summarize|SummaryColumns|Runner)\.	t.add(center.median).add(center.se_median).add(center.p90).add(center.rms);	t.add(center.median).add(center.se_median).add(center.p90).add(center.median);
summary-bias-se-of-abs	experiments/src/runner.cpp	test_experiments	^(Summarize|SummaryColumns|Runner)\.	t.add(radius.mean).add(radius.se_mean).add(radius.median);	t.add(radius.mean).add(abs_radius.se_mean).add(radius.median);
records-failed-kept	experiments/src/records.cpp	test_experiments	^(Summarize|SummaryColumns)\.	if (r.failed) {	if (r.failed && false) {
records-mean-iterations-kept-only	experiments/src/records.cpp	test_experiments	^(Summarize|SummaryColumns)\.	row.mean_iterations = c.iterations / c.trials;	row.mean_iterations = c.iterations / (c.trials - c.failures);
kcr-ratio-first-diagonal	experiments/src/kcr.cpp	test_experiments	^(Kcr2|Kcr3)\.	r.kcr_ratio[static_cast<std::size_t>(k)] = e[k] * e[k] / K(k, k);	r.kcr_ratio[static_cast<std::size_t>(k)] = e[k] * e[k] / K(0, 0);
kcr-arc-cross-term-sign	experiments/src/kcr.cpp	test_experiments	^(Kcr2|Kcr3)\.	K(0, 2) = K(2, 0) = -scale * c1 / det;	K(0, 2) = K(2, 0) = scale * c1 / det;
resume-accepts-other-run	experiments/src/runner.cpp	test_experiments	^Runner\.	if (!differences.empty()) {	if (differences.empty() && false) {
resume-ignores-fingerprint	experiments/src/runner.cpp	test_experiments	^Runner\.	if (!get(in, pos, fp) || fp != fingerprint || !get(in, pos, count)	if (!get(in, pos, fp) || (fp != fingerprint && false) || !get(in, pos, count)
judge-ignores-radius	experiments/src/adversarial_corpus.cpp	test_adversarial	^AdversarialJudge\.	std::abs(v.radius_error) <= t.radius_tolerance;	true;
judge-ignores-normal	experiments/src/adversarial_corpus.cpp	test_adversarial	^AdversarialJudge\.	v.normal_error <= t.normal_tolerance;	true;
corpus-exact-tolerance-loosened	experiments/src/adversarial_corpus.cpp	test_adversarial	^Adversarial(Expectations|Judge)\.	constexpr double kExactRelative = 1e-9;	constexpr double kExactRelative = 1e-6;
corpus-kcr-multiple-loosened	experiments/src/adversarial_corpus.cpp	test_adversarial	^Adversarial(Expectations|Judge)\.	constexpr double kKcrMultiple = 8.0;	constexpr double kKcrMultiple = 16.0;
study-failure-rule-100r	experiments/src/circle2_study.cpp	test_experiments	^StudyKcr\.	fit.circle.radius > 10.0 * t.truth.radius	fit.circle.radius > 100.0 * t.truth.radius
report-ankle-reproduced-always	reports/src/section_ankle_workspace.cpp	arcid	^reports\.ankle_finding$	} else if (!rows.empty() && worst <= spec.tolerance) {	} else if (!rows.empty()) {
report-ankle-tolerance-10x	reports/src/section_ankle_workspace.cpp	arcid	^reports\.ankle_finding$	"mm", 1.45},	"mm", 14.5},
report-spearman-no-mid-rank	reports/src/rank_correlation.cpp	test_reports	^RankCorrelation\.	const double mean_rank = 0.5 * static_cast<double>(first + 1 + last);	const double mean_rank = static_cast<double>(first + 1);
report-spearman-unnormalised	reports/src/rank_correlation.cpp	test_reports	^RankCorrelation\.	return sxy / std::sqrt(sxx * syy);	return sxy / sxx;
report-fitter-column-swapped	reports/src/section_fitter_comparison.cpp	test_report_rendering	^ReportRendering\.	fmt(summary.number(r, "q_mean_ratio_converged")),	fmt(summary.number(r, "q_median_ratio_converged")),
report-se-rounding-3-digits	reports/src/section_common.cpp	test_report_rendering	^ReportRendering\.	return fmt(v) + " ± " + fmt(se, 2);	return fmt(v) + " ± " + fmt(se, 3);
report-se-difference-summed	reports/src/findings.cpp	test_report_rendering	^ReportRendering\.	c.se_difference = std::hypot(c.better.se, c.worse.se);	c.se_difference = c.better.se + c.worse.se;
named-options-int-range	core/include/arcid/core/named_options.hpp	test_core	^NamedOptions\.	*i <= std::numeric_limits<int>::max()) {	*i <= std::numeric_limits<std::int64_t>::max()) {
named-options-real-takes-int	core/include/arcid/core/named_options.hpp	test_core	^NamedOptions\.	if (i != nullptr) return void(field = static_cast<double>(*i));	if (i != nullptr && *i == 0) return void(field = 0.0);
registry-variant-options-base	fitters/src/registry.cpp	test_fitters_options	^OptionsByName\.	.with_options = options_by_name<Circle2FitFn>(options, bind)};	.with_options = options_by_name<Circle2FitFn>(OptionsOf<Fit>{}, bind)};
registry-projected-options-dropped	fitters/src/registry.cpp	test_fitters_options	^OptionsByName\.	in.error ? nullptr : projected(std::move(in.fit)),	in.error ? nullptr : projected(fit2->fit),
axis-options-by-name-dropped	fitters/src/axis/axis_methods.cpp	test_fitters_axis_methods	^AxisOptions\.	return [o](const AxisInput& input) { return Fit(input, o); };	return [o](const AxisInput& input) { return Fit(input, o.validate() ? o : Options{}); };
stop-summary-cap-ok	fitters/src/iteration.hpp	test_fitters_circle2	^(FitTermination|Registry/Circle2Methods)\.	return fit_success("iteration limit reached", iterations, cost, FitStatus::max_iterations);	return fit_success("iteration limit reached", iterations, cost, FitStatus::ok);
CATALOGUE
}

if [ "${1:-}" = "--list" ]; then
  catalogue | cut -f1,2,4
  exit 0
fi

work="$root/${ARCID_MUTANTS_DIR:-build-mutants}"
src="$work/src"
build="$src/build"
jobs="${ARCID_MUTANTS_JOBS:-2}"
# The scratch copy is the committed tree: uncommitted changes are not mutation-tested.
rm -rf "$src"
mkdir -p "$src"
git archive HEAD | tar -x -C "$src"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$src" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DARCID_BUILD_BENCH=OFF \
  "${launcher[@]}" >"$work/configure.log"
echo "mutants: building the unmutated scratch copy ($(git rev-parse --short HEAD))"
cmake --build "$build" -j "$jobs" >"$work/build.log" 2>&1 || { tail -20 "$work/build.log"; exit 1; }

selected=("$@")
# The catalogue lines to run, in the order asked for.
chosen() {
  if [ "${#selected[@]}" -eq 0 ]; then
    catalogue
    return
  fi
  for want in "${selected[@]}"; do
    catalogue | awk -F'\t' -v id="$want" '$1 == id' | grep . || echo "$want	unknown"
  done
}
killed=0 survived=0 stillborn=0 total=0
survivors=()
while IFS=$'\t' read -r id file target regex original mutated; do
  if [ "$file" = unknown ]; then
    printf '%-36s NOT IN THE CATALOGUE\n' "$id"
    continue
  fi
  total=$((total + 1))
  path="$src/$file"
  cp "$path" "$work/original"
  # Apply: the original text must occur exactly once.
  if ! ORIGINAL="$original" MUTATED="$mutated" python3 - "$path" <<'PY'
import os, sys
path = sys.argv[1]
text = open(path, encoding="utf-8").read()
old, new = os.environ["ORIGINAL"], os.environ["MUTATED"]
if text.count(old) != 1:
    sys.exit(f"{text.count(old)} occurrences of the original text")
open(path, "w", encoding="utf-8").write(text.replace(old, new))
PY
  then
    printf '%-36s NOT APPLIED (%s)\n' "$id" "$file"
    stillborn=$((stillborn + 1))
    continue
  fi
  start=$(date +%s)
  if ! cmake --build "$build" -j "$jobs" --target "$target" >"$work/$id.build.log" 2>&1; then
    verdict="stillborn"
    stillborn=$((stillborn + 1))
  elif (cd "$build" && ctest -R "$regex" --no-tests=error --timeout 300 -j "$jobs" \
          >"$work/$id.test.log" 2>&1); then
    verdict="SURVIVED"
    survived=$((survived + 1))
    survivors+=("$id")
  else
    verdict="killed"
    killed=$((killed + 1))
  fi
  cp "$work/original" "$path"
  printf '%-36s %-9s %4ss  %s\n' "$id" "$verdict" "$(($(date +%s) - start))" "$file"
done < <(chosen)
# Leave the scratch build unmutated.
cmake --build "$build" -j "$jobs" >/dev/null 2>&1 || true
echo "mutants: $total run, $killed killed, $survived survived, $stillborn stillborn ($(date -u +%F))"
[ "${#survivors[@]}" -eq 0 ] || echo "survivors: ${survivors[*]}"
