#include "crevasse/cracks/element.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace crevasse::cracks {

ElementFrame makeFrame(const std::array<Vec3, 3>& p) {
    ElementFrame f;
    f.centroid = (p[0] + p[1] + p[2]) / 3.0;
    const Vec3 e0 = p[1] - p[0];
    const Vec3 cross = e0.cross(p[2] - p[0]);
    const double twiceArea = cross.norm();
    f.area = 0.5 * twiceArea;
    if (twiceArea > 0.0 && e0.norm() > 0.0) {
        f.n = cross / twiceArea;
        f.u = e0.normalized();
        f.v = f.n.cross(f.u);
    }
    for (int i = 0; i < 3; ++i) {
        const Vec3 d = p[i] - f.centroid;
        f.local[i] = Vec2(d.dot(f.u), d.dot(f.v));
    }
    return f;
}

Mat3 barycentricMatrix(const std::array<Vec2, 3>& m) {
    Mat3 M;
    M << m[0].x(), m[1].x(), m[2].x(),
         m[0].y(), m[1].y(), m[2].y(),
         1.0, 1.0, 1.0;
    return M.inverse();
}

bool hasSoundFrame(const std::array<Vec3, 3>& p) {
    const ElementFrame f = makeFrame(p);
    if (!(f.area > 0.0)) return false;
    const Vec2 e1 = f.local[1] - f.local[0], e2 = f.local[2] - f.local[0];
    const double det = e1.x() * e2.y() - e1.y() * e2.x();
    const double longest2 = std::max({(p[1] - p[0]).squaredNorm(), (p[2] - p[1]).squaredNorm(), (p[0] - p[2]).squaredNorm()});
    return std::isfinite(det) && std::abs(det) > kSoundShape * longest2;
}

double largestSingularValue(const Mat3& beta) {
    Eigen::SelfAdjointEigenSolver<Mat3> eig;
    eig.computeDirect(beta.transpose() * beta, Eigen::EigenvaluesOnly);
    return std::sqrt(std::max(0.0, eig.eigenvalues()(2)));
}

Mat3 clampSingularValues(const Mat3& beta, double kappaMax) {
    if (!(kappaMax > 0.0) || largestSingularValue(beta) <= kappaMax) return beta;
    Eigen::JacobiSVD<Mat3> svd(beta, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Vector3d s = svd.singularValues();
    for (int k = 0; k < 3; ++k) s(k) = std::min(s(k), kappaMax);
    return svd.matrixU() * s.asDiagonal() * svd.matrixV().transpose();
}

ElementOperator makeOperator(const std::array<Vec3, 3>& p, const ElementFrame& frame, double kappaMax) {
    ElementOperator op;
    op.area = frame.area;
    const Mat3 beta = clampSingularValues(barycentricMatrix(frame.local), kappaMax);
    op.gradients = beta.leftCols<2>();
    op.toWorld.setZero();
    for (int j = 0; j < 3; ++j) op.toWorld += p[j] * op.gradients.row(j);
    return op;
}

std::array<Vec3, 3> nodeForces(const ElementOperator& op, const Mat2& sigma) {
    return {cornerForce(op, sigma, 0), cornerForce(op, sigma, 1), cornerForce(op, sigma, 2)};
}

StressParts splitStress(const Mat2& sigma) {
    StressParts parts;
    const double a = sigma(0, 0), b = 0.5 * (sigma(0, 1) + sigma(1, 0)), c = sigma(1, 1);
    const double mean = 0.5 * (a + c);
    const double radius = std::sqrt(0.25 * (a - c) * (a - c) + b * b);
    const double high = mean + radius, low = mean - radius;
    Mat2 sym;
    sym << a, b, b, c;
    if (low >= 0.0) {
        parts.tensile = sym;
    } else if (high <= 0.0) {
        parts.compressive = sym;
    } else {
        // Projector on the eigenvector of `high`: (sigma - low I) / (high - low).
        const Mat2 projHigh = (sym - low * Mat2::Identity()) / (high - low);
        parts.tensile = high * projHigh;
        parts.compressive = low * (Mat2::Identity() - projHigh);
    }
    return parts;
}

Mat3 outerOverNorm(const Vec3& x) {
    const double len = x.norm();
    if (len == 0.0) return Mat3::Zero();
    return x * x.transpose() / len;
}

PrincipalValue largestEigen(const Mat3& zeta) {
    Eigen::SelfAdjointEigenSolver<Mat3> eig;
    eig.computeDirect(0.5 * (zeta + zeta.transpose()));
    PrincipalValue pv;
    pv.value = eig.eigenvalues()(2);
    pv.direction = eig.eigenvectors().col(2).normalized();
    return pv;
}

double largestEigenBound(const Mat3& zeta) {
    double bound = -1e300;
    for (int r = 0; r < 3; ++r) {
        double off = 0.0;
        for (int c = 0; c < 3; ++c)
            if (c != r) off += std::abs(zeta(r, c));
        bound = std::max(bound, zeta(r, r) + off);
    }
    return bound;
}

Mat2 toFrame(const Mat3& worldStress, const ElementFrame& frame) {
    const Mat32 e = frame.axes();
    return e.transpose() * worldStress * e;
}

Mat3 toWorld(const Mat2& sigma, const ElementFrame& frame) {
    const Mat32 e = frame.axes();
    return e * sigma * e.transpose();
}

Mat2 rotateIntoChild(const Mat2& sigma, const ElementFrame& parent, const ElementFrame& child) {
    const Mat2 R = parent.axes().transpose() * child.axes();
    return R.transpose() * sigma * R;
}

}  // namespace crevasse::cracks
