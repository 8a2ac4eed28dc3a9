#include "dynamics/identification.hpp"

#include <cmath>
#include <string>

#include "model/model.hpp"
#include "simplification/evaluator.hpp"

namespace eomgen {

BaseRegressorEvaluator::BaseRegressorEvaluator(const Model& model, const BaseParameters& b,
                                               const std::vector<double>& parameter_values)
    : n_(model.dof()), nb_(static_cast<int>(b.parameters.size())) {
    std::vector<GiNaC::ex> outputs;
    for (const auto& row : b.Y_base) outputs.insert(outputs.end(), row.begin(), row.end());
    GiNaC::exmap constants;
    for (size_t k = 0; k < model.parameters.size() && k < parameter_values.size(); ++k)
        constants[model.parameters[k].symbol] = GiNaC::numeric(parameter_values[k]);
    std::vector<GiNaC::symbol> inputs = model.q();
    for (const auto& s : model.qd()) inputs.push_back(s);
    for (const auto& s : model.qdd()) inputs.push_back(s);
    eval_ = std::make_unique<Evaluator>(outputs, inputs, constants);
}

Eigen::MatrixXd BaseRegressorEvaluator::operator()(const double* q, const double* qd, const double* qdd) const {
    std::vector<double> in(q, q + n_);
    in.insert(in.end(), qd, qd + n_);
    in.insert(in.end(), qdd, qdd + n_);
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Y(n_, nb_);
    eval_->evaluate(in.data(), Y.data());
    return Y;
}

namespace {

// The unweighted stacked regressor and torques.
struct Stacked {
    Eigen::MatrixXd A;
    Eigen::VectorXd b;
};

// Where sample k was read, for a refusal.
SourceLocation sample_location(const Measurements& d, int k) {
    return SourceLocation{d.file, k < static_cast<int>(d.lines.size()) ? d.lines[static_cast<size_t>(k)] : 0, 1};
}

Stacked stack(const BaseRegressorEvaluator& Y, const Measurements& d) {
    const int n = static_cast<int>(d.q.cols()), S = d.samples();
    Stacked s;
    for (int k = 0; k < S; ++k) {
        const Eigen::VectorXd q = d.q.row(k).transpose(), qd = d.qd.row(k).transpose(), qdd = d.qdd.row(k).transpose();
        const Eigen::MatrixXd Yk = Y(q.data(), qd.data(), qdd.data());
        // Velocities squared beyond the double range (|qd| > 1e154), accelerations
        // that overflow with a parameter: a regressor entry that is not a number.
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < Yk.cols(); ++j)
                if (!std::isfinite(Yk(i, j)))
                    throw ModelError(sample_location(d, k),
                                     "the regressor here is not finite (equation of joint " + std::to_string(i + 1) +
                                         ", base parameter pi_base" + std::to_string(j + 1) +
                                         "): the velocities or accelerations are beyond double arithmetic");
        if (k == 0) {
            s.A.resize(n * S, Yk.cols());
            s.b.resize(n * S);
        }
        s.A.middleRows(k * n, n) = Yk;
        s.b.segment(k * n, n) = d.tau.row(k).transpose();
    }
    return s;
}

Identification solve(const Stacked& s, int n, const Eigen::VectorXd& w) {
    const int rows = static_cast<int>(s.A.rows()), nb = static_cast<int>(s.A.cols());
    Eigen::VectorXd rw(rows);
    for (int r = 0; r < rows; ++r) rw[r] = w[r % n];
    const Eigen::MatrixXd A = rw.asDiagonal() * s.A;
    const Eigen::VectorXd b = rw.asDiagonal() * s.b;
    // Columns scaled to unit norm in two steps, by the largest entry and then by the
    // norm of what is left, so that nothing overflows: with g = 1e308 a column of
    // 2000 entries near 1e308 has a norm of 4e309, beyond the double range, and its
    // scale = largest · norm is never formed (1/scale = (1/largest)(1/norm)).
    Eigen::VectorXd largest_entry(nb), rest_norm(nb);
    Eigen::MatrixXd As = A;
    for (int j = 0; j < nb; ++j) {
        largest_entry[j] = A.col(j).cwiseAbs().maxCoeff();
        if (!(largest_entry[j] > 0)) largest_entry[j] = 1;
        As.col(j) /= largest_entry[j];
        rest_norm[j] = As.col(j).norm();
        if (!(rest_norm[j] > 0)) rest_norm[j] = 1;
        As.col(j) /= rest_norm[j];
    }
    auto unscaled = [&](const Eigen::VectorXd& x) { return x.cwiseQuotient(rest_norm).cwiseQuotient(largest_entry); };
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(As, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const Eigen::VectorXd& sv = svd.singularValues();
    const double tol = 1e-9 * sv[0];
    int rank = 0;
    while (rank < nb && sv[rank] > tol) ++rank;
    if (rank < nb) {
        const Eigen::MatrixXd N = svd.matrixV().rightCols(nb - rank);
        std::vector<int> which;
        for (int j = 0; j < nb; ++j)
            if (N.row(j).squaredNorm() > 1e-12) which.push_back(j);
        throw NotIdentifiable(rank, which);
    }
    Identification out;
    const Eigen::VectorXd xs = svd.matrixV() * (sv.cwiseInverse().asDiagonal() * (svd.matrixU().transpose() * b));
    out.estimate = unscaled(xs);
    const Eigen::VectorXd r = b - A * out.estimate;
    out.sigma = std::sqrt(r.squaredNorm() / (rows - nb));
    const Eigen::MatrixXd VS = svd.matrixV() * sv.cwiseInverse().asDiagonal();
    out.std = unscaled(VS.rowwise().norm() * out.sigma);
    out.scaled_condition_number = sv[0] / sv[nb - 1];
    // (of A itself; A divided by its largest entry first, which leaves the ratio as
    // it is and keeps the SVD inside the double range)
    const double largest = A.cwiseAbs().maxCoeff();
    const Eigen::JacobiSVD<Eigen::MatrixXd> plain(largest > 0 ? Eigen::MatrixXd(A / largest) : A);
    out.condition_number = plain.singularValues()[0] / plain.singularValues()[nb - 1];
    const Eigen::VectorXd e = s.b - s.A * out.estimate;
    out.residual_rms = std::sqrt(e.squaredNorm() / rows);
    out.joint_residual_rms = Eigen::VectorXd::Zero(n);
    for (int k = 0; k < rows; ++k) out.joint_residual_rms[k % n] += e[k] * e[k];
    out.joint_residual_rms = (out.joint_residual_rms / (rows / n)).cwiseSqrt();
    out.joint_weights = w;
    out.rows = rows;
    out.samples = rows / n;
    // Numbers are finite or refused: an estimate, its deviation or a residual beyond
    // the double range is no result.
    for (int j = 0; j < nb; ++j)
        if (!std::isfinite(out.estimate[j]) || !std::isfinite(out.std[j]))
            throw std::invalid_argument("the estimate of pi_base" + std::to_string(j + 1) +
                                        " is beyond double arithmetic (" + std::to_string(out.estimate[j]) +
                                        "): the data's magnitudes are too extreme");
    if (!std::isfinite(out.residual_rms))
        throw std::invalid_argument("the residual is beyond double arithmetic: the torques' magnitudes are too extreme");
    return out;
}

}  // namespace

Identification identify(const BaseRegressorEvaluator& Y, const Measurements& data, const IdentificationOptions& options) {
    const int n = static_cast<int>(data.q.cols());
    const Stacked s = stack(Y, data);
    const int nb = static_cast<int>(s.A.cols());
    if (nb == 0) throw std::invalid_argument("the model has no base parameters to identify (no inertia moves)");
    if (s.A.rows() <= nb)
        throw std::invalid_argument(std::to_string(data.samples()) + " samples give " + std::to_string(s.A.rows()) +
                                    " equations, not more than the " + std::to_string(nb) +
                                    " base parameters: more samples are needed");
    Eigen::VectorXd w = Eigen::VectorXd::Ones(n);
    if (!options.joint_weights.empty()) {
        if (static_cast<int>(options.joint_weights.size()) != n)
            throw std::invalid_argument("expected " + std::to_string(n) + " weights (one per joint), got " +
                                        std::to_string(options.joint_weights.size()));
        for (int i = 0; i < n; ++i) {
            w[i] = options.joint_weights[static_cast<size_t>(i)];
            if (!(w[i] > 0) || !std::isfinite(w[i]))
                throw std::invalid_argument("the weights must be positive and finite (weight " + std::to_string(i + 1) +
                                            " is " + std::to_string(w[i]) + ")");
        }
        // Only their ratios matter: the largest is made 1 (1e300 for every joint is
        // the same as 1). Beyond 1e12 the lighter joints' equations would carry less
        // than the double's precision beside the others', and the estimate would be
        // noise presented as a result.
        w /= w.maxCoeff();
        if (w.minCoeff() < 1e-12)
            throw std::invalid_argument("the weights differ by a factor of more than 1e12: the equations of the "
                                        "lighter joints would be below double precision beside the others' (give "
                                        "weights within 1e12 of each other)");
    }
    Identification first = solve(s, n, w);
    if (!options.reweight) return first;
    const double worst = first.joint_residual_rms.maxCoeff();
    if (!(worst > 0)) return first;  // an exact fit: nothing to reweight by
    for (int i = 0; i < n; ++i) w[i] = 1 / std::max(first.joint_residual_rms[i], 1e-12 * worst);
    w /= w.maxCoeff();
    return solve(s, n, w);
}

}  // namespace eomgen
