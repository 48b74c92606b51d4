#include "fdyn/analysis/trim_spec.hpp"

#include "fdyn/body/rigid_body.hpp"
#include "fdyn/io/errors.hpp"
#include "fdyn/math/rotation.hpp"

namespace fdyn {

namespace {
// Typical magnitudes per unit for the eigenvector shares (modes()).
constexpr double kTypVelocity = 10.0, kTypAngle = 0.1, kTypRate = 0.1, kTypLength = 10.0;
}  // namespace

LinearModel TrimSpecification::linearize(const Vehicle& v, const VehicleTrim& t, const LinearizeRequest& r) const {
  return chart_linearize(v, t.env, chart(v), t.x, t.u, r);
}

std::vector<double> TrimSpecification::modal_scales(const Vehicle& v, const LinearModel& lm) const {
  const LinearizationChart c = chart(v);
  std::vector<double> s;
  for (int i : lm.state_index) s.push_back(c.typical_scale.at(static_cast<std::size_t>(i)));
  return s;
}

LinearizationChart rigid_body_chart(const Vehicle& v, const std::vector<bool>& fast_extra) {
  const int nx = static_cast<int>(v.states().size());
  if (nx < rb::kSize) throw InputError("linearize: vehicle '" + v.name() + "' has no rigid-body state");
  LinearizationChart c;
  std::vector<int> full;  // state index of each coordinate (-1: an Euler angle)
  auto add = [&](int i, double scale) {
    c.coordinates.push_back(v.states()[static_cast<std::size_t>(i)]);
    c.typical_scale.push_back(scale);
    c.fast.push_back(false);
    full.push_back(i);
  };
  add(rb::kPos + 1, kTypLength);
  for (int i = 0; i < 3; ++i) add(rb::kVel + i, kTypVelocity);
  for (const char* n : {"theta", "psi", "gamma"}) {
    c.coordinates.push_back({n, "rad"});
    c.typical_scale.push_back(kTypAngle);
    c.fast.push_back(false);
    full.push_back(-1);
  }
  for (int i = 0; i < 3; ++i) add(rb::kOmega + i, kTypRate);
  for (int i = rb::kSize; i < nx; ++i) {
    add(i, 1.0);
    const std::size_t k = static_cast<std::size_t>(i - rb::kSize);
    c.fast.back() = k < fast_extra.size() && fast_extra[k];
  }
  for (auto& s : c.coordinates)
    if (s.unit.empty()) s.unit = "-";
  const int n = static_cast<int>(full.size());
  c.to_chart = [full, n](const Vec& x, Vec& xi) {
    xi.resize(n);
    const EulerAngles e = RigidBodyState::from(x.data()).euler();
    for (int i = 0; i < n; ++i) xi(i) = full[static_cast<std::size_t>(i)] >= 0 ? x(full[static_cast<std::size_t>(i)]) : 0.0;
    xi(4) = e.theta;
    xi(5) = e.psi;
    xi(6) = e.gamma;
  };
  c.to_state = [full, n](const Vec& xi, const Vec& x_ref, Vec& x) {
    x = x_ref;
    for (int i = 0; i < n; ++i)
      if (full[static_cast<std::size_t>(i)] >= 0) x(full[static_cast<std::size_t>(i)]) = xi(i);
    EulerAngles e;
    e.theta = xi(4);
    e.psi = xi(5);
    e.gamma = xi(6);
    const Quat q = quat_normal_from_body(e);
    x(rb::kQuat) = q.w();
    x(rb::kQuat + 1) = q.x();
    x(rb::kQuat + 2) = q.y();
    x(rb::kQuat + 3) = q.z();
  };
  c.rate = [full, n](const Vec& x, const Vec& xdot, Vec& xi_dot) {
    xi_dot.resize(n);
    for (int i = 0; i < n; ++i)
      xi_dot(i) = full[static_cast<std::size_t>(i)] >= 0 ? xdot(full[static_cast<std::size_t>(i)]) : 0.0;
    const Vec3 er = euler_rates(RigidBodyState::from(x.data()).euler(), x.segment<3>(rb::kOmega));
    xi_dot.segment<3>(4) = er;
  };
  return c;
}

LinearizationChart subset_chart(const Vehicle& v, const std::vector<int>& keep, std::vector<double> typical_scale) {
  LinearizationChart c;
  for (int i : keep) c.coordinates.push_back(v.states().at(static_cast<std::size_t>(i)));
  c.typical_scale = typical_scale.empty() ? std::vector<double>(keep.size(), 1.0) : std::move(typical_scale);
  c.fast.assign(keep.size(), false);
  const int n = static_cast<int>(keep.size());
  c.to_chart = [keep, n](const Vec& x, Vec& xi) {
    xi.resize(n);
    for (int i = 0; i < n; ++i) xi(i) = x(keep[static_cast<std::size_t>(i)]);
  };
  c.to_state = [keep, n](const Vec& xi, const Vec& x_ref, Vec& x) {
    x = x_ref;
    for (int i = 0; i < n; ++i) x(keep[static_cast<std::size_t>(i)]) = xi(i);
  };
  c.rate = [keep, n](const Vec&, const Vec& xdot, Vec& xi_dot) {
    xi_dot.resize(n);
    for (int i = 0; i < n; ++i) xi_dot(i) = xdot(keep[static_cast<std::size_t>(i)]);
  };
  return c;
}

LinearModel chart_linearize(const Vehicle& v, const Environment& env, const LinearizationChart& c, const Vec& x0,
                            const Vec& u0, const LinearizeRequest& r) {
  std::vector<int> oi;
  for (const auto& name : r.outputs) {
    const int k = v.output_index(name);
    if (k < 0) {
      std::string list;
      for (const auto& s : v.outputs()) list += (list.empty() ? "" : ", ") + s.name;
      throw InputError("linearize: unknown output '" + name + "' (outputs: " + list + ")");
    }
    oi.push_back(k);
  }
  const int n = static_cast<int>(c.coordinates.size());
  const int m = static_cast<int>(oi.size());
  Vec xi0;
  c.to_chart(x0, xi0);
  Vec xs(x0.size()), xd(x0.size()), yfull(static_cast<Eigen::Index>(v.outputs().size()));
  auto f = [&](const Vec& xi, const Vec& u, Vec& out) {
    c.to_state(xi, x0, xs);
    v.derivatives(0.0, xs, u, env, xd);
    c.rate(xs, xd, out);
  };
  auto h = [&](const Vec& xi, const Vec& u, Vec& out) {
    c.to_state(xi, x0, xs);
    v.output(0.0, xs, u, env, yfull);
    out.resize(m);
    for (int i = 0; i < m; ++i) out(i) = yfull(oi[static_cast<std::size_t>(i)]);
  };
  const Vec hx = step_rule(xi0, {}, r.relative_step), hu = step_rule(u0, {}, r.relative_step);
  Mat A = central_jacobian([&](const Vec& xi, Vec& o) { f(xi, u0, o); }, xi0, hx, n);
  Mat B = central_jacobian([&](const Vec& u, Vec& o) { f(xi0, u, o); }, u0, hu, n);
  Mat C(m, n), D(m, u0.size());
  if (m > 0) {
    C = central_jacobian([&](const Vec& xi, Vec& o) { h(xi, u0, o); }, xi0, hx, m);
    D = central_jacobian([&](const Vec& u, Vec& o) { h(xi0, u, o); }, u0, hu, m);
  }
  LinearModel lm;
  lm.x = x0;
  lm.u = u0;
  lm.inputs = v.inputs();
  for (int i : oi) lm.outputs.push_back(v.outputs()[static_cast<std::size_t>(i)]);
  lm.xdot.resize(x0.size());
  v.derivatives(0.0, x0, u0, env, lm.xdot);
  lm.input_step = hu;
  std::vector<int> slow, fastc;
  for (int i = 0; i < n; ++i) (r.rigid && c.fast[static_cast<std::size_t>(i)] ? fastc : slow).push_back(i);
  const int ns = static_cast<int>(slow.size()), nf = static_cast<int>(fastc.size());
  for (int i : slow) lm.states.push_back(c.coordinates[static_cast<std::size_t>(i)]), lm.state_index.push_back(i);
  lm.state_step.resize(ns);
  for (int k = 0; k < ns; ++k) lm.state_step(k) = hx(slow[static_cast<std::size_t>(k)]);
  if (nf == 0) {
    lm.A = A;
    lm.B = B;
    lm.C = C;
    lm.D = D;
    return lm;
  }
  auto pick = [](const Mat& M, const std::vector<int>& rows, const std::vector<int>& cols) {
    Mat R(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(cols.size()));
    for (std::size_t i = 0; i < rows.size(); ++i)
      for (std::size_t j = 0; j < cols.size(); ++j) R(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = M(rows[i], cols[j]);
    return R;
  };
  std::vector<int> all_u(static_cast<std::size_t>(u0.size())), all_y(static_cast<std::size_t>(m));
  for (std::size_t i = 0; i < all_u.size(); ++i) all_u[i] = static_cast<int>(i);
  for (std::size_t i = 0; i < all_y.size(); ++i) all_y[i] = static_cast<int>(i);
  const Mat Aff = pick(A, fastc, fastc);
  const Eigen::FullPivLU<Mat> lu(Aff);
  if (!lu.isInvertible()) throw NumericalError("linearize --rigid: the fast block of A is singular");
  const Mat Afs = pick(A, fastc, slow), Bf = pick(B, fastc, all_u);
  const Mat X = lu.solve(Afs), Y = lu.solve(Bf);
  lm.A = pick(A, slow, slow) - pick(A, slow, fastc) * X;
  lm.B = pick(B, slow, all_u) - pick(A, slow, fastc) * Y;
  if (m > 0) {
    lm.C = pick(C, all_y, slow) - pick(C, all_y, fastc) * X;
    lm.D = D - pick(C, all_y, fastc) * Y;
  }
  return lm;
}

}  // namespace fdyn
