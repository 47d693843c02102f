// SPDX-License-Identifier: MIT
// The everyday operations, rota vs GLM vs Eigen, float, on the same pre-generated inputs (fixed
// seed): the products mat3 * mat3, mat4 * mat4, mat3 * vec3, mat4 * vec4, transform_point,
// quat * quat, rotate(q, v); the conversions quat -> mat3, mat3 -> quat, quat -> mat4, trs; and
// normalize, nlerp, inverse (mat3, mat4, quat), affine_inverse. Each is a per-call loop
// out[i] = f(a[i], b[i]...) over 1024 elements in cache, each library on its own types (converted
// outside the timing). Beside each time, max_err: the largest error of the outputs against the
// same operation in long double (rota's long double functions, or the exact input for mat3 ->
// quat), absolute for unit-scale results, relative to the largest |element| for the inverses.
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <rota/interop/eigen.hpp>
#include <rota/interop/glm.hpp>
#include <rota/rota.hpp>
#include <type_traits>
#include <vector>

#include "common.hpp"

namespace {

using L = long double;
constexpr std::size_t count = 1024;

struct inputs {
    std::vector<rota::quatf> a, b;       // unit quaternions, uniform on the sphere
    std::vector<rota::quatf> raw;        // any length in [0.5, 2] (normalize, inverse)
    std::vector<rota::quat<L>> a_exact;  // the long double quaternions a was rounded from
    std::vector<rota::mat3f> r, r2;      // rotations, rounded from to_mat3 of long double quaternions
    std::vector<rota::mat4f> m4, m4b;    // random entries in [-1, 1]
    std::vector<rota::mat3f> m3;         // random entries in [-1, 1] plus 3 I: condition numbers below ~10
    std::vector<rota::mat4f> m4i;        // random entries in [-1, 1] plus 4 I (the inverses' inputs)
    std::vector<rota::mat4f> affine;     // trs(t, q, s), t in [-10, 10]^3, s in [0.5, 2]^3
    std::vector<rota::vec3f> v, s;       // v in [-1, 1]^3; s in [0.5, 2]^3
    std::vector<rota::vec4f> v4;         // in [-1, 1]^4
    std::vector<float> t;                // in [0, 1]
    inputs() {
        rota_bench::rng g(20241219);
        const auto u = [&g](double lo = -1, double hi = 1) { return static_cast<float>(g.uniform(lo, hi)); };
        const auto unit = [&g] {
            for (;;) {
                const auto c = [&g] { return static_cast<L>(g.uniform(-1, 1)); };
                const rota::quat<L> q{c(), c(), c(), c()};
                const L n2 = rota::length_squared(q);
                if (n2 > 1e-4L && n2 <= 1) return q / std::sqrt(n2);
            }
        };
        const auto m4_random = [&u] {
            return rota::mat4f::from_cols({u(), u(), u(), u()}, {u(), u(), u(), u()}, {u(), u(), u(), u()},
                                          {u(), u(), u(), u()});
        };
        for (std::size_t i = 0; i < count; ++i) {
            const rota::quat<L> qa = unit(), qb = unit(), qr = unit();
            a_exact.push_back(qa);
            a.push_back(rota::cast<float>(qa));
            b.push_back(rota::cast<float>(qb));
            raw.push_back(rota::cast<float>(qr * static_cast<L>(g.uniform(0.5, 2))));
            r.push_back(rota::cast<float>(rota::to_mat3(qa)));
            r2.push_back(rota::cast<float>(rota::to_mat3(qb)));
            m3.push_back(rota::mat3f::from_cols({u(), u(), u()}, {u(), u(), u()}, {u(), u(), u()}) +
                         rota::mat3f::diagonal({3, 3, 3}));
            m4.push_back(m4_random());
            m4i.push_back(m4_random() + rota::mat4f::diagonal({4, 4, 4, 4}));
            m4b.push_back(m4_random());
            v.push_back({u(), u(), u()});
            s.push_back({u(0.5, 2), u(0.5, 2), u(0.5, 2)});
            v4.push_back({u(), u(), u(), u()});
            t.push_back(u(0, 1));
            affine.push_back(rota::trs(rota::vec3f{u(-10, 10), u(-10, 10), u(-10, 10)}, b.back(), s.back()));
        }
    }
};
const inputs& data() {
    static const inputs d;
    return d;
}

// ---- the timed loop -------------------------------------------------------------------------------

// out[i] = op(x[i]...) over arrays already in the library's types; returns the outputs.
template <class Op, class... X>
auto timed_loop(benchmark::State& state, Op op, const std::vector<X>&... x) {
    using R = decltype(op(x[0]...));
    std::vector<R> out(count);
    for (auto _ : state) {
        for (std::size_t i = 0; i < count; ++i) out[i] = op(x[i]...);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(count));
    return out;
}

template <class To, class X>
auto convert(const std::vector<X>& xs, To to) {
    std::vector<decltype(to(xs[0]))> out;
    out.reserve(xs.size());
    for (const X& x : xs) out.push_back(to(x));
    return out;
}

// ---- each library's types, and back to rota's (for the error) ------------------------------------

struct to_rota {
    template <class X>
    X operator()(const X& x) const {
        return x;
    }
};
struct to_glm {
    template <class X>
    auto operator()(const X& x) const {
        if constexpr (std::is_floating_point_v<X>)
            return x;
        else
            return rota::to_glm(x);
    }
};
struct to_eigen {
    template <class X>
    auto operator()(const X& x) const {
        if constexpr (std::is_floating_point_v<X>)
            return x;
        else
            return rota::to_eigen(x);
    }
};
struct back_to_rota {
    template <class X>
    auto operator()(const X& x) const {
        if constexpr (std::is_same_v<X, Eigen::Vector3f> || std::is_same_v<X, Eigen::Vector4f> ||
                      std::is_same_v<X, Eigen::Matrix3f> || std::is_same_v<X, Eigen::Matrix4f> ||
                      std::is_same_v<X, Eigen::Quaternionf>)
            return rota::from_eigen(x);
        else if constexpr (std::is_same_v<X, glm::vec3> || std::is_same_v<X, glm::vec4> ||
                           std::is_same_v<X, glm::mat3> || std::is_same_v<X, glm::mat4> || std::is_same_v<X, glm::quat>)
            return rota::from_glm(x);
        else
            return x;
    }
};

// ---- errors ---------------------------------------------------------------------------------------

// The components of a rota value, as long doubles.
template <class T>
std::array<L, 3> parts(const rota::vec3<T>& v) {
    return {L(v.x), L(v.y), L(v.z)};
}
template <class T>
std::array<L, 4> parts(const rota::vec4<T>& v) {
    return {L(v.x), L(v.y), L(v.z), L(v.w)};
}
template <class T>
std::array<L, 4> parts(const rota::quat<T>& q) {
    return {L(q.x), L(q.y), L(q.z), L(q.w)};
}
template <class T>
std::array<L, 9> parts(const rota::mat3<T>& m) {
    std::array<L, 9> p{};
    for (std::size_t c = 0; c < 3; ++c)
        for (std::size_t r = 0; r < 3; ++r) p[3 * c + r] = L(m(r, c));
    return p;
}
template <class T>
std::array<L, 16> parts(const rota::mat4<T>& m) {
    std::array<L, 16> p{};
    for (std::size_t c = 0; c < 4; ++c)
        for (std::size_t r = 0; r < 4; ++r) p[4 * c + r] = L(m(r, c));
    return p;
}

enum class error_kind { absolute, relative, sign_free };

// max |out - ref| over the elements (relative: over the largest |ref element|; sign_free: q and -q
// are the same rotation, the nearer sign counts).
template <class Out, class Ref>
double max_error(const std::vector<Out>& out, const std::vector<Ref>& ref, error_kind kind) {
    L worst = 0;
    for (std::size_t i = 0; i < out.size(); ++i) {
        const auto o = parts(back_to_rota{}(out[i]));
        const auto r = parts(ref[i]);
        L scale = 1, dot = 0;
        if (kind == error_kind::relative) {
            scale = 0;
            for (const L x : r) scale = std::fabs(x) > scale ? std::fabs(x) : scale;
        }
        for (std::size_t k = 0; k < r.size(); ++k) dot += o[k] * r[k];
        const L sign = kind == error_kind::sign_free && dot < 0 ? -1 : 1;
        for (std::size_t k = 0; k < r.size(); ++k) {
            const L e = std::fabs(o[k] - sign * r[k]) / scale;
            worst = e > worst ? e : worst;
        }
    }
    return static_cast<double>(worst);
}

// ---- registration ---------------------------------------------------------------------------------

// Registers "<name>/float/1024/<variant>" for rota, GLM and Eigen: `op` is called on each library's
// converted inputs; the outputs are compared with `ref` (long double).
template <class Op, class Ref, class... X>
void add_op(const char* name, const char* variant, Op op, const std::vector<Ref>& ref, error_kind kind,
            const std::vector<X>&... x) {
    rota_bench::add(rota_bench::bench_name(name, "float", count, variant), [=, &ref](benchmark::State& state) {
        const auto out = timed_loop(state, op, x...);
        state.counters["max_err"] = benchmark::Counter(max_error(out, ref, kind));
    });
}
template <class Lib, class Op, class Ref, class... X>
void add_lib(const char* name, const char* variant, Lib lib, Op op, const std::vector<Ref>& ref, error_kind kind,
             const std::vector<X>&... x) {
    add_op(name, variant, op, ref, kind, convert(x, lib)...);
}

// The long double reference f(x[i]...) with the inputs widened.
template <class F, class... X>
auto reference(F f, const std::vector<X>&... x) {
    std::vector<decltype(f(rota::cast<L>(x[0])...))> out;
    for (std::size_t i = 0; i < count; ++i) out.push_back(f(rota::cast<L>(x[i])...));
    return out;
}

struct op_refs {
    std::vector<rota::mat3<L>> mat3_product, quat_to_mat3, mat3_inverse;
    std::vector<rota::mat4<L>> mat4_product, quat_to_mat4, trs, mat4_inverse, affine_inverse;
    std::vector<rota::vec3<L>> mat3_vec3, transform_point, rotate;
    std::vector<rota::vec4<L>> mat4_vec4;
    std::vector<rota::quat<L>> quat_product, normalize, nlerp, slerp, quat_inverse;
    explicit op_refs(const inputs& d) {
        mat3_product = reference([](const auto& a, const auto& b) { return a * b; }, d.r, d.r2);
        mat4_product = reference([](const auto& a, const auto& b) { return a * b; }, d.m4, d.m4b);
        mat3_vec3 = reference([](const auto& m, const auto& v) { return m * v; }, d.r, d.v);
        mat4_vec4 = reference([](const auto& m, const auto& v) { return m * v; }, d.m4, d.v4);
        transform_point =
            reference([](const auto& m, const auto& p) { return rota::transform_point(m, p); }, d.affine, d.v);
        quat_product = reference([](const auto& a, const auto& b) { return a * b; }, d.a, d.b);
        rotate = reference([](const auto& q, const auto& v) { return rota::rotate(q, v); }, d.a, d.v);
        quat_to_mat3 = reference([](const auto& q) { return rota::to_mat3(q); }, d.a);
        quat_to_mat4 = reference([](const auto& q) { return rota::to_mat4(q); }, d.a);
        trs = reference([](const auto& t, const auto& q, const auto& s) { return rota::trs(t, q, s); }, d.v, d.a, d.s);
        normalize = reference([](const auto& q) { return rota::normalize(q); }, d.raw);
        for (std::size_t i = 0; i < count; ++i) {
            nlerp.push_back(rota::nlerp(rota::cast<L>(d.a[i]), rota::cast<L>(d.b[i]), static_cast<L>(d.t[i])));
            slerp.push_back(rota::slerp(rota::cast<L>(d.a[i]), rota::cast<L>(d.b[i]), static_cast<L>(d.t[i])));
        }
        mat3_inverse = reference([](const auto& m) { return rota::inverse(m); }, d.m3);
        mat4_inverse = reference([](const auto& m) { return rota::inverse(m); }, d.m4i);
        quat_inverse = reference([](const auto& q) { return rota::inverse(q); }, d.raw);
        affine_inverse = reference([](const auto& m) { return rota::affine_inverse(m); }, d.affine);
    }
};

const bool registered = [] {
    const inputs& d = data();
    static const op_refs ref(d);
    const auto absolute = error_kind::absolute, relative = error_kind::relative, sign_free = error_kind::sign_free;
    const to_rota rota_types;
    const to_glm glm_types;
    const to_eigen eigen_types;
    const auto product = [](const auto& p, const auto& q) { return p * q; };
    // Eigen's products are expression templates: evaluate them into the plain type.
    const auto eigen_product = [](const auto& p, const auto& q) {
        return typename Eigen::internal::remove_all<decltype(p * q)>::type::PlainObject(p * q);
    };

    add_lib("mat3_product", "rota", rota_types, product, ref.mat3_product, absolute, d.r, d.r2);
    add_lib("mat3_product", "glm", glm_types, product, ref.mat3_product, absolute, d.r, d.r2);
    add_lib("mat3_product", "eigen", eigen_types, eigen_product, ref.mat3_product, absolute, d.r, d.r2);

    add_lib("mat4_product", "rota", rota_types, product, ref.mat4_product, absolute, d.m4, d.m4b);
    add_lib("mat4_product", "glm", glm_types, product, ref.mat4_product, absolute, d.m4, d.m4b);
    add_lib("mat4_product", "eigen", eigen_types, eigen_product, ref.mat4_product, absolute, d.m4, d.m4b);

    add_lib("mat3_vec3", "rota", rota_types, product, ref.mat3_vec3, absolute, d.r, d.v);
    add_lib("mat3_vec3", "glm", glm_types, product, ref.mat3_vec3, absolute, d.r, d.v);
    add_lib("mat3_vec3", "eigen", eigen_types, eigen_product, ref.mat3_vec3, absolute, d.r, d.v);

    add_lib("mat4_vec4", "rota", rota_types, product, ref.mat4_vec4, absolute, d.m4, d.v4);
    add_lib("mat4_vec4", "glm", glm_types, product, ref.mat4_vec4, absolute, d.m4, d.v4);
    add_lib("mat4_vec4", "eigen", eigen_types, eigen_product, ref.mat4_vec4, absolute, d.m4, d.v4);

    add_lib(
        "transform_point", "rota", rota_types,
        [](const rota::mat4f& m, const rota::vec3f& p) { return rota::transform_point(m, p); }, ref.transform_point,
        relative, d.affine, d.v);
    add_lib(
        "transform_point", "glm", glm_types,
        [](const glm::mat4& m, const glm::vec3& p) { return glm::vec3(m * glm::vec4(p, 1.0f)); }, ref.transform_point,
        relative, d.affine, d.v);
    {
        // Eigen's affine transform type (a 4x4 matrix whose last row is known), as Eigen users hold poses.
        std::vector<Eigen::Affine3f> affine;
        for (const rota::mat4f& m : d.affine) affine.emplace_back(rota::to_eigen(m));
        add_op(
            "transform_point", "eigen",
            [](const Eigen::Affine3f& m, const Eigen::Vector3f& p) -> Eigen::Vector3f { return m * p; },
            ref.transform_point, relative, affine, convert(d.v, eigen_types));
    }

    add_lib("quat_product", "rota", rota_types, product, ref.quat_product, absolute, d.a, d.b);
    add_lib("quat_product", "glm", glm_types, product, ref.quat_product, absolute, d.a, d.b);
    add_lib("quat_product", "eigen", eigen_types, product, ref.quat_product, absolute, d.a, d.b);

    add_lib(
        "rotate", "rota", rota_types, [](const rota::quatf& q, const rota::vec3f& v) { return rota::rotate(q, v); },
        ref.rotate, absolute, d.a, d.v);
    add_lib("rotate", "glm", glm_types, product, ref.rotate, absolute, d.a, d.v);
    add_lib(
        "rotate", "eigen", eigen_types,
        [](const Eigen::Quaternionf& q, const Eigen::Vector3f& v) -> Eigen::Vector3f { return q * v; }, ref.rotate,
        absolute, d.a, d.v);

    add_lib(
        "quat_to_mat3", "rota", rota_types, [](const rota::quatf& q) { return rota::to_mat3(q); }, ref.quat_to_mat3,
        absolute, d.a);
    add_lib(
        "quat_to_mat3", "rota_unit", rota_types, [](const rota::quatf& q) { return rota::to_mat3_unit(q); },
        ref.quat_to_mat3, absolute, d.a);
    add_lib(
        "quat_to_mat3", "glm", glm_types, [](const glm::quat& q) { return glm::mat3_cast(q); }, ref.quat_to_mat3,
        absolute, d.a);
    add_lib(
        "quat_to_mat3", "eigen", eigen_types,
        [](const Eigen::Quaternionf& q) -> Eigen::Matrix3f { return q.toRotationMatrix(); }, ref.quat_to_mat3, absolute,
        d.a);

    add_lib(
        "mat3_to_quat", "rota", rota_types, [](const rota::mat3f& m) { return rota::to_quat(m); }, d.a_exact, sign_free,
        d.r);
    add_lib(
        "mat3_to_quat", "glm", glm_types, [](const glm::mat3& m) { return glm::quat_cast(m); }, d.a_exact, sign_free,
        d.r);
    add_lib(
        "mat3_to_quat", "eigen", eigen_types,
        [](const Eigen::Matrix3f& m) -> Eigen::Quaternionf { return Eigen::Quaternionf(m); }, d.a_exact, sign_free,
        d.r);

    add_lib(
        "quat_to_mat4", "rota", rota_types, [](const rota::quatf& q) { return rota::to_mat4(q); }, ref.quat_to_mat4,
        absolute, d.a);
    add_lib(
        "quat_to_mat4", "rota_unit", rota_types, [](const rota::quatf& q) { return rota::to_mat4_unit(q); },
        ref.quat_to_mat4, absolute, d.a);
    add_lib(
        "quat_to_mat4", "glm", glm_types, [](const glm::quat& q) { return glm::mat4_cast(q); }, ref.quat_to_mat4,
        absolute, d.a);
    add_lib(
        "quat_to_mat4", "eigen", eigen_types,
        [](const Eigen::Quaternionf& q) -> Eigen::Matrix4f { return Eigen::Affine3f(q).matrix(); }, ref.quat_to_mat4,
        absolute, d.a);

    add_lib(
        "trs", "rota", rota_types,
        [](const rota::vec3f& t, const rota::quatf& q, const rota::vec3f& s) { return rota::trs(t, q, s); }, ref.trs,
        relative, d.v, d.a, d.s);
    add_lib(
        "trs", "rota_unit", rota_types,
        [](const rota::vec3f& t, const rota::quatf& q, const rota::vec3f& s) { return rota::trs_unit(t, q, s); },
        ref.trs, relative, d.v, d.a, d.s);
    add_lib(
        "trs", "glm", glm_types,
        // the scaled columns of mat4_cast, then the translation: glm::translate(glm::scale(...)) would
        // multiply whole matrices.
        [](const glm::vec3& t, const glm::quat& q, const glm::vec3& s) {
            glm::mat4 m = glm::scale(glm::mat4_cast(q), s);
            m[3] = glm::vec4(t, 1.0f);
            return m;
        },
        ref.trs, relative, d.v, d.a, d.s);
    add_lib(
        "trs", "eigen", eigen_types,
        [](const Eigen::Vector3f& t, const Eigen::Quaternionf& q, const Eigen::Vector3f& s) -> Eigen::Matrix4f {
            Eigen::Affine3f m;
            m.fromPositionOrientationScale(t, q, s);
            return m.matrix();
        },
        ref.trs, relative, d.v, d.a, d.s);

    add_lib(
        "normalize", "rota", rota_types, [](const rota::quatf& q) { return rota::normalize(q); }, ref.normalize,
        absolute, d.raw);
    add_lib(
        "normalize", "glm", glm_types, [](const glm::quat& q) { return glm::normalize(q); }, ref.normalize, absolute,
        d.raw);
    add_lib(
        "normalize", "eigen", eigen_types, [](const Eigen::Quaternionf& q) { return q.normalized(); }, ref.normalize,
        absolute, d.raw);

    add_lib(
        "nlerp", "rota", rota_types,
        [](const rota::quatf& a, const rota::quatf& b, float t) { return rota::nlerp(a, b, t); }, ref.nlerp, absolute,
        d.a, d.b, d.t);
    // GLM and Eigen have no shortest-path nlerp: the same formula written with their operations.
    add_lib(
        "nlerp", "glm", glm_types,
        [](const glm::quat& a, const glm::quat& b, float t) {
            return glm::normalize((1.0f - t) * a + (glm::dot(a, b) < 0.0f ? -t : t) * b);
        },
        ref.nlerp, absolute, d.a, d.b, d.t);
    add_lib(
        "nlerp", "eigen", eigen_types,
        [](const Eigen::Quaternionf& a, const Eigen::Quaternionf& b, float t) {
            const float tb = a.dot(b) < 0.0f ? -t : t;
            return Eigen::Quaternionf((1.0f - t) * a.coeffs() + tb * b.coeffs()).normalized();
        },
        ref.nlerp, absolute, d.a, d.b, d.t);

    // slerp beside nlerp (the docs' nlerp-against-slerp and slerp_fast-against-slerp figures come from
    // this group and the nlerp group of the same run).
    add_lib(
        "slerp", "rota", rota_types,
        [](const rota::quatf& a, const rota::quatf& b, float t) { return rota::slerp(a, b, t); }, ref.slerp, sign_free,
        d.a, d.b, d.t);
    add_lib(
        "slerp", "rota_fast", rota_types,
        [](const rota::quatf& a, const rota::quatf& b, float t) { return rota::slerp_fast(a, b, t); }, ref.slerp,
        sign_free, d.a, d.b, d.t);
    add_lib(
        "slerp", "glm", glm_types, [](const glm::quat& a, const glm::quat& b, float t) { return glm::slerp(a, b, t); },
        ref.slerp, sign_free, d.a, d.b, d.t);
    add_lib(
        "slerp", "eigen", eigen_types,
        [](const Eigen::Quaternionf& a, const Eigen::Quaternionf& b, float t) { return a.slerp(t, b); }, ref.slerp,
        sign_free, d.a, d.b, d.t);

    add_lib(
        "mat3_inverse", "rota", rota_types, [](const rota::mat3f& m) { return rota::inverse(m); }, ref.mat3_inverse,
        relative, d.m3);
    add_lib(
        "mat3_inverse", "glm", glm_types, [](const glm::mat3& m) { return glm::inverse(m); }, ref.mat3_inverse,
        relative, d.m3);
    add_lib(
        "mat3_inverse", "eigen", eigen_types, [](const Eigen::Matrix3f& m) -> Eigen::Matrix3f { return m.inverse(); },
        ref.mat3_inverse, relative, d.m3);

    add_lib(
        "mat4_inverse", "rota", rota_types, [](const rota::mat4f& m) { return rota::inverse(m); }, ref.mat4_inverse,
        relative, d.m4i);
    add_lib(
        "mat4_inverse", "glm", glm_types, [](const glm::mat4& m) { return glm::inverse(m); }, ref.mat4_inverse,
        relative, d.m4i);
    add_lib(
        "mat4_inverse", "eigen", eigen_types, [](const Eigen::Matrix4f& m) -> Eigen::Matrix4f { return m.inverse(); },
        ref.mat4_inverse, relative, d.m4i);

    add_lib(
        "quat_inverse", "rota", rota_types, [](const rota::quatf& q) { return rota::inverse(q); }, ref.quat_inverse,
        relative, d.raw);
    add_lib(
        "quat_inverse", "glm", glm_types, [](const glm::quat& q) { return glm::inverse(q); }, ref.quat_inverse,
        relative, d.raw);
    add_lib(
        "quat_inverse", "eigen", eigen_types, [](const Eigen::Quaternionf& q) { return q.inverse(); }, ref.quat_inverse,
        relative, d.raw);

    add_lib(
        "affine_inverse", "rota", rota_types, [](const rota::mat4f& m) { return rota::affine_inverse(m); },
        ref.affine_inverse, relative, d.affine);
    add_lib(
        "affine_inverse", "glm", glm_types, [](const glm::mat4& m) { return glm::affineInverse(m); },
        ref.affine_inverse, relative, d.affine);
    {
        std::vector<Eigen::Affine3f> affine;
        for (const rota::mat4f& m : d.affine) affine.emplace_back(rota::to_eigen(m));
        add_op(
            "affine_inverse", "eigen",
            [](const Eigen::Affine3f& m) -> Eigen::Matrix4f { return m.inverse(Eigen::Affine).matrix(); },
            ref.affine_inverse, relative, affine);
    }
    return true;
}();

}  // namespace
