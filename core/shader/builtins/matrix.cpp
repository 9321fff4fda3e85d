// GLSL 4.50 §8.6 Matrix Functions: matrixCompMult, outerProduct, transpose,
// determinant, inverse, on float and double matrices (column-major: column c,
// row r is component c·rows + r).
//
// determinant and inverse are cofactor expansions (2×2: ad − bc; 3×3 along the
// first row, as Mesa's _determinant_mat3; 4×4 along the first column), each
// product rounded, no FMA; inverse multiplies the adjugate by 1/determinant,
// as Mesa's _inverse_mat*. Mesa's 4×4 forms (glm's SubFactor order) round in
// another order, so 4×4 results may differ from llvmpipe's in the last bits
// (docs/glsl-builtins.md). A singular matrix gives ±inf or NaN (undefined).
#include "shader/builtins/builtin_lanes.h"
#include "shader/builtins/sections.h"

namespace pl::shader::detail {
namespace {

template <class T>
struct Matrix {
    const BuiltinArgument& a;
    int rows;
    const Lanes<T>& operator()(int column, int row) const { return in<T>(a, column * rows + row); }
};

template <class T>
Lanes<T> determinant2(const Matrix<T>& m) {
    return m(0, 0) * m(1, 1) - m(1, 0) * m(0, 1);
}

template <class T>
Lanes<T> determinant3(const Matrix<T>& m) {
    // Expansion along the first row: m(c, 0) times its cofactor.
    Lanes<T> c0 = m(1, 1) * m(2, 2) - m(2, 1) * m(1, 2);
    Lanes<T> c1 = m(0, 1) * m(2, 2) - m(2, 1) * m(0, 2);
    Lanes<T> c2 = m(0, 1) * m(1, 2) - m(1, 1) * m(0, 2);
    return m(0, 0) * c0 - m(1, 0) * c1 + m(2, 0) * c2;
}

// cofactor(c, r) of a 4×4 matrix: (−1)^(c+r) times the 3×3 determinant
// without column c and row r, that one expanded along its first column.
template <class T>
Lanes<T> cofactor4(const Matrix<T>& m, int c, int r) {
    int cs[3], rs[3];
    for (int i = 0, n = 0; i < 4; ++i)
        if (i != c) cs[n++] = i;
    for (int i = 0, n = 0; i < 4; ++i)
        if (i != r) rs[n++] = i;
    auto minor = [&](int r0, int r1) { return m(cs[1], r0) * m(cs[2], r1) - m(cs[2], r0) * m(cs[1], r1); };
    Lanes<T> d = m(cs[0], rs[0]) * minor(rs[1], rs[2]) - m(cs[0], rs[1]) * minor(rs[0], rs[2]) +
                 m(cs[0], rs[2]) * minor(rs[0], rs[1]);
    return (c + r) % 2 ? -d : d;
}

// det along column 0: Σ_r m(0, r) · cofactor(0, r).
template <class T>
Lanes<T> determinant4(const Matrix<T>& m) {
    Lanes<T> det = m(0, 0) * cofactor4(m, 0, 0);
    for (int r = 1; r < 4; ++r) det = det + m(0, r) * cofactor4(m, 0, r);
    return det;
}

template <class T>
void inverse2(const Matrix<T>& m, const BuiltinArgument& result) {
    const Lanes<T> inv = splatLanes<T>(1) / determinant2(m);
    out<T>(result, 0) = m(1, 1) * inv;
    out<T>(result, 1) = -m(0, 1) * inv;
    out<T>(result, 2) = -m(1, 0) * inv;
    out<T>(result, 3) = m(0, 0) * inv;
}

template <class T>
void inverse3(const Matrix<T>& m, const BuiltinArgument& result) {
    using L = Lanes<T>;
    const L inv = splatLanes<T>(1) / determinant3(m);
    // inverse = adjugate / det; adjugate(c, r) = cofactor(r, c).
    const L a[9] = {
        m(1, 1) * m(2, 2) - m(2, 1) * m(1, 2),    -(m(0, 1) * m(2, 2) - m(2, 1) * m(0, 2)),
        m(0, 1) * m(1, 2) - m(1, 1) * m(0, 2),    -(m(1, 0) * m(2, 2) - m(2, 0) * m(1, 2)),
        m(0, 0) * m(2, 2) - m(2, 0) * m(0, 2),    -(m(0, 0) * m(1, 2) - m(1, 0) * m(0, 2)),
        m(1, 0) * m(2, 1) - m(2, 0) * m(1, 1),    -(m(0, 0) * m(2, 1) - m(2, 0) * m(0, 1)),
        m(0, 0) * m(1, 1) - m(1, 0) * m(0, 1),
    };
    for (int k = 0; k < 9; ++k) out<T>(result, k) = a[k] * inv;
}

// inverse(c, r) = cofactor(r, c) / det (the adjugate is the cofactors transposed).
template <class T>
void inverse4(const Matrix<T>& m, const BuiltinArgument& result) {
    const Lanes<T> inv = splatLanes<T>(1) / determinant4(m);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) out<T>(result, c * 4 + r) = cofactor4(m, r, c) * inv;
}

template <class T>
bool matrix(TOperator op, const BuiltinArgument* args, int argCount, const BuiltinArgument& result) {
    const ValueShape s = args[0].shape;
    switch (op) {
        // matrixCompMult(x, y): component by component (glslang: EOpMul on two
        // matrices of one shape, as an aggregate call).
        case glslang::EOpMul:
            if (argCount != 2 || s.columns < 2 || args[1].shape.columns != s.columns || args[1].shape.rows != s.rows)
                return false;
            map2<T, T, T>(args, result, [](Lanes<T> a, Lanes<T> b) { return a * b; });
            return true;
        // outerProduct(c, r): c·rᵀ, a matrix of r's size columns and c's size rows.
        case glslang::EOpOuterProduct: {
            if (argCount != 2) return false;
            const int rows = args[0].shape.components(), columns = args[1].shape.components();
            for (int j = 0; j < columns; ++j)
                for (int i = 0; i < rows; ++i) out<T>(result, j * rows + i) = in<T>(args[0], i) * in<T>(args[1], j);
            return true;
        }
        case glslang::EOpTranspose:
            for (int c = 0; c < s.columns; ++c)
                for (int r = 0; r < s.rows; ++r) out<T>(result, r * s.columns + c) = in<T>(args[0], c * s.rows + r);
            return true;
        case glslang::EOpDeterminant: {
            const Matrix<T> m{args[0], s.rows};
            if (s.columns != s.rows) return false;
            if (s.rows == 2) out<T>(result, 0) = determinant2(m);
            else if (s.rows == 3) out<T>(result, 0) = determinant3(m);
            else if (s.rows == 4) out<T>(result, 0) = determinant4(m);
            else return false;
            return true;
        }
        case glslang::EOpMatrixInverse: {
            const Matrix<T> m{args[0], s.rows};
            if (s.columns != s.rows) return false;
            if (s.rows == 2) inverse2(m, result);
            else if (s.rows == 3) inverse3(m, result);
            else if (s.rows == 4) inverse4(m, result);
            else return false;
            return true;
        }
        default: return false;
    }
}

}  // namespace

bool evaluateMatrix(TOperator op, const BuiltinArgument* args, int argCount, const BuiltinArgument& result) {
    if (argCount < 1) return false;
    bool done = false;
    withFloating(args[0].shape.type, [&](auto tag) { done = matrix<decltype(tag)>(op, args, argCount, result); });
    return done;
}

}  // namespace pl::shader::detail
