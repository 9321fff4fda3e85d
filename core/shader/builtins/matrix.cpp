// GLSL 4.50 §8.6 Matrix Functions: matrixCompMult, outerProduct, transpose,
// determinant, inverse, on float and double matrices (column-major: column c,
// row r is component c·rows + r).
//
// determinant and inverse are cofactor expansions along the first column, each
// product rounded, no FMA, and inverse divides the adjugate by the determinant:
// for 2×2 and 3×3 that is llvmpipe's order, bit for bit (measured,
// tests/shader_builtins_llvmpipe_test.cpp); the 4×4 forms follow the same
// pattern, not measured (docs/glsl-builtins.md). A singular matrix gives ±inf
// or NaN (undefined by the spec).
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

// The determinant of the 3×3 matrix of columns cs and rows rs of m, expanded
// along its first column: m(c0, r0)·M0 − m(c0, r1)·M1 + m(c0, r2)·M2, each
// minor M = m(c1, ·)·m(c2, ·) − m(c2, ·)·m(c1, ·) (llvmpipe's order, measured).
template <class T>
Lanes<T> determinant3(const Matrix<T>& m, const int cs[3], const int rs[3]) {
    auto minor = [&](int r0, int r1) { return m(cs[1], r0) * m(cs[2], r1) - m(cs[2], r0) * m(cs[1], r1); };
    return m(cs[0], rs[0]) * minor(rs[1], rs[2]) - m(cs[0], rs[1]) * minor(rs[0], rs[2]) +
           m(cs[0], rs[2]) * minor(rs[0], rs[1]);
}

// cofactor(c, r) of an n×n matrix (n = 3, 4): (−1)^(c+r) times the determinant
// without column c and row r.
template <class T>
Lanes<T> cofactor(const Matrix<T>& m, int n, int c, int r) {
    int cs[3], rs[3];
    for (int i = 0, k = 0; i < n; ++i)
        if (i != c) cs[k++] = i;
    for (int i = 0, k = 0; i < n; ++i)
        if (i != r) rs[k++] = i;
    Lanes<T> d;
    if (n == 3) d = m(cs[0], rs[0]) * m(cs[1], rs[1]) - m(cs[1], rs[0]) * m(cs[0], rs[1]);
    else d = determinant3(m, cs, rs);
    return (c + r) % 2 ? -d : d;
}

// det along column 0: m(0, 0)·C(0, 0) + m(0, 1)·C(0, 1) + …, left to right.
template <class T>
Lanes<T> determinant(const Matrix<T>& m, int n) {
    if (n == 2) return determinant2(m);
    if (n == 3) {
        const int cs[3] = {0, 1, 2}, rs[3] = {0, 1, 2};
        return determinant3(m, cs, rs);
    }
    Lanes<T> det = m(0, 0) * cofactor(m, 4, 0, 0);
    for (int r = 1; r < 4; ++r) det = det + m(0, r) * cofactor(m, 4, 0, r);
    return det;
}

// inverse(c, r) = cofactor(r, c) / det: the adjugate divided by the determinant,
// element by element (llvmpipe divides; multiplying by 1/det differs in the last bit).
template <class T>
void inverse(const Matrix<T>& m, int n, const BuiltinArgument& result) {
    const Lanes<T> det = determinant(m, n);
    if (n == 2) {
        out<T>(result, 0) = m(1, 1) / det;
        out<T>(result, 1) = -m(0, 1) / det;
        out<T>(result, 2) = -m(1, 0) / det;
        out<T>(result, 3) = m(0, 0) / det;
        return;
    }
    for (int c = 0; c < n; ++c)
        for (int r = 0; r < n; ++r) out<T>(result, c * n + r) = cofactor(m, n, r, c) / det;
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
        case glslang::EOpDeterminant:
            if (s.columns != s.rows || s.rows < 2 || s.rows > 4) return false;
            out<T>(result, 0) = determinant(Matrix<T>{args[0], s.rows}, s.rows);
            return true;
        case glslang::EOpMatrixInverse:
            if (s.columns != s.rows || s.rows < 2 || s.rows > 4) return false;
            inverse(Matrix<T>{args[0], s.rows}, s.rows, result);
            return true;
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
