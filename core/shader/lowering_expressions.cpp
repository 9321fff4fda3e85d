// Lowering, part 2: operators (§5), constructors (§5.4), indexing and
// swizzles (§5.5–5.7), built-in function calls (§8, evaluated by
// core/shader/builtins) and derivatives (§8.14, on the 2×2 quads).
#include <optional>

#include <glslang/MachineIndependent/localintermediate.h>

#include "shader/lowering_internal.h"

namespace pl::shader::lowering {

using namespace glslang;

namespace {

bool isLValueChain(TIntermTyped* n) {
    if (n->getAsSymbolNode()) return true;
    if (auto* b = n->getAsBinaryNode()) {
        switch (b->getOp()) {
            case EOpIndexDirect: case EOpIndexIndirect: case EOpIndexDirectStruct: case EOpVectorSwizzle:
                return isLValueChain(b->getLeft());
            default: return false;
        }
    }
    return false;
}

int constantIndex(TIntermTyped* n) {
    TIntermConstantUnion* c = n->getAsConstantUnion();
    if (!c) throw Unsupported("index is not a constant", n->getLoc());
    const TConstUnion& u = c->getConstArray()[0];
    return u.getType() == EbtUint ? int(u.getUConst()) : u.getIConst();
}

ValueShape shapeOf(const TType& t) {
    if (t.isMatrix()) return {basicTypeOf(t), uint8_t(t.getMatrixCols()), uint8_t(t.getMatrixRows())};
    return {basicTypeOf(t), 1, uint8_t(t.getVectorSize())};
}

bool isConversion(TOperator op) { return op >= EOpConvInt8ToBool && op <= EOpConvDoubleToFloat; }

TOperator arithmeticOfAssign(TOperator op) {
    switch (op) {
        case EOpAddAssign: return EOpAdd;
        case EOpSubAssign: return EOpSub;
        case EOpMulAssign: return EOpMul;
        case EOpVectorTimesMatrixAssign: return EOpVectorTimesMatrix;
        case EOpVectorTimesScalarAssign: return EOpVectorTimesScalar;
        case EOpMatrixTimesScalarAssign: return EOpMatrixTimesScalar;
        case EOpMatrixTimesMatrixAssign: return EOpMatrixTimesMatrix;
        case EOpDivAssign: return EOpDiv;
        case EOpModAssign: return EOpMod;
        case EOpAndAssign: return EOpAnd;
        case EOpInclusiveOrAssign: return EOpInclusiveOr;
        case EOpExclusiveOrAssign: return EOpExclusiveOr;
        case EOpLeftShiftAssign: return EOpLeftShift;
        case EOpRightShiftAssign: return EOpRightShift;
        default: return EOpNull;
    }
}

}  // namespace

// --- indexing ---------------------------------------------------------------

LValue Lowerer::indexed(TIntermBinary* node) {
    TIntermTyped* left = node->getLeft();
    const TType& baseType = left->getType();
    LValue base;
    if (isLValueChain(left)) {
        base = lvalue(left);
    } else {
        // An rvalue indexed (f()[1], vec3(a, b, c)[i], (a + b).xy): in registers of its own.
        Value v = rvalue(left);
        int first = permanent(v.size());
        for (int i = 0; i < v.size(); ++i) emit(Base::Mov, v.types[size_t(i)], first + i, v.regs[size_t(i)]);
        base.types = v.types;
        for (int i = 0; i < v.size(); ++i) base.locs.push_back(Location{first + i});
    }
    LValue out;
    out.root = base.root;
    out.memberType = base.memberType;
    out.memberName = base.memberName;
    out.memberOffset = base.memberOffset;
    auto take = [&](int from, int count) {
        for (int i = from; i < from + count; ++i) {
            out.locs.push_back(base.locs.at(size_t(i)));
            out.types.push_back(base.types.at(size_t(i)));
        }
    };
    int elementSize = 1, elements = 1;
    if (baseType.isArray()) {
        elementSize = componentCount(TType(baseType, 0));
        elements = std::max(baseType.getOuterArraySize(), 1);
    } else if (baseType.isMatrix()) {
        elementSize = baseType.getMatrixRows();
        elements = baseType.getMatrixCols();
    } else {
        elements = baseType.getVectorSize();
    }
    switch (node->getOp()) {
        case EOpIndexDirect: {
            int k = constantIndex(node->getRight());
            if (k < 0 || k >= elements) throw Unsupported("index out of range", node->getLoc());
            take(k * elementSize, elementSize);
            return out;
        }
        case EOpIndexDirectStruct: {
            int k = constantIndex(node->getRight());
            int offset = 0;
            const TTypeList& members = *baseType.getStruct();
            for (int m = 0; m < k; ++m) offset += componentCount(*members[size_t(m)].type);
            take(offset, componentCount(*members[size_t(k)].type));
            // Only a member of the whole variable (not of an array element): its offset is then the root's.
            if (base.root && !base.memberType && !base.root->getType().isArray() &&
                componentCount(base.root->getType()) == componentCount(baseType)) {
                out.memberType = members[size_t(k)].type;  // root.member: recorded by its own name
                out.memberName = members[size_t(k)].type->getFieldName().c_str();
                out.memberOffset = offset;
            }
            return out;
        }
        case EOpVectorSwizzle: {
            for (TIntermNode* c : node->getRight()->getAsAggregate()->getSequence())
                take(constantIndex(c->getAsTyped()), 1);
            return out;
        }
        case EOpIndexIndirect: {
            // A per-lane index (§5.7): lane l reads element index[l]. Out of range
            // is undefined (§5.7); it is clamped so it reads inside the variable.
            Value index = convertTo(rvalue(node->getRight()), BasicType::Int);
            int scaled = index.regs.at(0);
            if (elementSize != 1) {
                scaled = temp();
                emit(Base::Mul, BasicType::Int, scaled, index.regs[0], constant(BasicType::Int, elementSize));
            }
            const Location& first = base.locs.at(0);
            bool contiguous = true;
            for (int i = 0; i < int(base.locs.size()); ++i) {
                const Location& l = base.locs[size_t(i)];
                if (first.index == kNoIndex) contiguous &= l.index == kNoIndex && l.reg >= 0 && l.reg == first.reg + i;
                else contiguous &= l.index == first.index && l.base == first.base && l.reg == first.reg + i;
            }
            if (!contiguous) {  // a swizzled or temporary base: copy it to registers of its own
                Value v = load(base);
                int regs = permanent(v.size());
                for (int i = 0; i < v.size(); ++i) emit(Base::Mov, v.types[size_t(i)], regs + i, v.regs[size_t(i)]);
                base.locs.clear();
                for (int i = 0; i < v.size(); ++i) base.locs.push_back(Location{regs + i});
                base.root = nullptr;
                out.root = nullptr;
            }
            const Location& f = base.locs[0];
            // a[i][j]: the indices add up in one span, once for the whole element, so that
            // a third index (a[i][j][k] = …) still finds its base contiguous and writes in place.
            int summed = kNoIndex;
            if (f.index != kNoIndex) {
                summed = temp();
                emit(Base::Add, BasicType::Int, summed, f.index, scaled);
            }
            for (int j = 0; j < elementSize; ++j) {
                Location l;
                if (f.index == kNoIndex) {
                    l.base = f.reg;
                    l.reg = j;
                    l.span = elements * elementSize;
                    l.index = scaled;
                } else {
                    l.base = f.base;
                    l.reg = f.reg + j;
                    l.span = f.span;
                    l.index = summed;
                }
                out.locs.push_back(l);
                out.types.push_back(base.types.at(size_t(j)));
            }
            return out;
        }
        default: throw Unsupported("not an l-value", node->getLoc());
    }
}

LValue Lowerer::lvalue(TIntermTyped* node) {
    if (auto* s = node->getAsSymbolNode()) return symbolLValue(s);
    if (auto* b = node->getAsBinaryNode()) return indexed(b);
    throw Unsupported("not an l-value", node->getLoc());
}

// --- operators ---------------------------------------------------------------

Value Lowerer::arithmetic(TOperator op, const Value& aIn, const Value& bIn, const TType& resultType,
                          const TType& aType, const TType& bType, const TSourceLoc& loc) {
    Value a = aIn, b = bIn;
    BasicType t = a.types.empty() ? BasicType::Float : a.types[0];
    bool shift = op == EOpLeftShift || op == EOpRightShift;
    if (!shift && !b.types.empty() && b.types[0] != t) b = convertTo(b, t);
    Value r;
    auto binop = [&](Base base, BasicType type, int x, int y) {
        int d = temp();
        emit(base, type, d, x, y);
        return d;
    };
    // Matrix products (§5.10): a column-major matrix times a vector is the sum
    // of the columns scaled by the vector's components, added left to right
    // (as Mesa lowers it; no fused multiply-add).
    auto matTimesVec = [&](const std::vector<int>& m, int cols, int rows, const std::vector<int>& v) {
        std::vector<int> out;
        for (int row = 0; row < rows; ++row) {
            int acc = binop(Base::Mul, t, m[size_t(row)], v[0]);
            for (int c = 1; c < cols; ++c)
                acc = binop(Base::Add, t, acc, binop(Base::Mul, t, m[size_t(c * rows + row)], v[size_t(c)]));
            out.push_back(acc);
        }
        return out;
    };
    switch (op) {
        case EOpMatrixTimesVector: {
            r.regs = matTimesVec(a.regs, aType.getMatrixCols(), aType.getMatrixRows(), b.regs);
            break;
        }
        case EOpVectorTimesMatrix: {  // v·M: column c is dot(v, M[c])
            int rows = bType.getMatrixRows();
            for (int c = 0; c < bType.getMatrixCols(); ++c) {
                int acc = binop(Base::Mul, t, a.regs[0], b.regs[size_t(c * rows)]);
                for (int k = 1; k < rows; ++k)
                    acc = binop(Base::Add, t, acc, binop(Base::Mul, t, a.regs[size_t(k)], b.regs[size_t(c * rows + k)]));
                r.regs.push_back(acc);
            }
            break;
        }
        case EOpMatrixTimesMatrix: {
            int k = aType.getMatrixCols(), rows = aType.getMatrixRows();
            for (int c = 0; c < bType.getMatrixCols(); ++c) {
                std::vector<int> column(b.regs.begin() + c * k, b.regs.begin() + (c + 1) * k);
                for (int x : matTimesVec(a.regs, k, rows, column)) r.regs.push_back(x);
            }
            break;
        }
        case EOpEqual: case EOpNotEqual: {
            if (resultType.getVectorSize() == 1 && !resultType.isVector()) {
                // Aggregate (in)equality: all components equal (§5.9).
                int acc = -1;
                for (int i = 0; i < a.size(); ++i) {
                    int e = binop(Base::Eq, a.types[size_t(i)], a.regs[size_t(i)],
                                  b.regs[size_t(std::min(i, b.size() - 1))]);
                    acc = i == 0 ? e : binop(Base::BitAnd, BasicType::Bool, acc, e);
                }
                if (op == EOpNotEqual) acc = binop(Base::BitNot, BasicType::Bool, acc, 0);
                r.regs.push_back(acc);
                r.types.push_back(BasicType::Bool);
                return r;
            }
            [[fallthrough]];
        }
        default: {
            Base base;
            switch (op) {
                case EOpAdd: base = Base::Add; break;
                case EOpSub: base = Base::Sub; break;
                case EOpMul: case EOpVectorTimesScalar: case EOpMatrixTimesScalar: base = Base::Mul; break;
                case EOpDiv: base = Base::Div; break;
                case EOpMod: base = Base::Mod; break;
                case EOpRightShift: base = Base::Shr; break;
                case EOpLeftShift: base = Base::Shl; break;
                case EOpAnd: base = Base::BitAnd; break;
                case EOpInclusiveOr: base = Base::BitOr; break;
                case EOpExclusiveOr: case EOpLogicalXor: base = Base::BitXor; break;
                case EOpLessThan: base = Base::Lt; break;
                case EOpGreaterThan: base = Base::Gt; break;
                case EOpLessThanEqual: base = Base::Le; break;
                case EOpGreaterThanEqual: base = Base::Ge; break;
                case EOpEqual: case EOpVectorEqual: base = Base::Eq; break;
                case EOpNotEqual: case EOpVectorNotEqual: base = Base::Ne; break;
                default: throw Unsupported("operator not supported by the interpreter", loc);
            }
            int n = std::max(a.size(), b.size());
            for (int i = 0; i < n; ++i)  // a scalar operand applies to every component (§5.9)
                r.regs.push_back(binop(base, t, a.regs[size_t(std::min(i, a.size() - 1))],
                                       b.regs[size_t(std::min(i, b.size() - 1))]));
            break;
        }
    }
    r.types.assign(r.regs.size(), basicTypeOf(resultType));
    return r;
}

Value Lowerer::logical(TOperator op, TIntermBinary* node) {
    // && and || evaluate their right side only where the left one leaves it
    // undecided (§5.9), lane by lane. A right side without effects (nor any
    // call: its records would need a guard) is computed in every lane, as any
    // temporary: the same value, no mask.
    if (!hasEffects(node->getRight())) {
        Value a = rvalue(node->getLeft());
        Value b = rvalue(node->getRight());
        int d = temp();
        emit(op == EOpLogicalAnd ? Base::BitAnd : Base::BitOr, BasicType::Bool, d, a.regs[0], b.regs[0]);
        return Value{{d}, {BasicType::Bool}};
    }
    Value a = toTemps(rvalue(node->getLeft()));
    int entry = temp();
    emit(Base::Mov, BasicType::Int, entry, kExec);
    int m = temp();
    emit(Base::MaskFromBool, BasicType::Bool, m, a.regs[0]);
    emit(op == EOpLogicalAnd ? Base::MaskAnd : Base::MaskAndNot, BasicType::Bool, kExec, entry, m);
    Value b = rvalue(node->getRight());
    emit(Base::Mov, BasicType::Int, kExec, entry);
    int d = temp();
    emit(op == EOpLogicalAnd ? Base::BitAnd : Base::BitOr, BasicType::Bool, d, a.regs[0], b.regs[0]);
    return Value{{d}, {BasicType::Bool}};
}

Value Lowerer::ternary(TIntermSelection* node) {
    auto select = [&](const Value& c, const Value& x, const Value& y) {
        Value r;
        for (int i = 0; i < x.size(); ++i) {
            int d = temp();
            emit(Base::Select, x.types[size_t(i)], d, c.regs[0], x.regs[size_t(i)], y.regs[size_t(i)]);
            r.regs.push_back(d);
            r.types.push_back(x.types[size_t(i)]);
        }
        return r;
    };
    // ?: (§5.8) evaluates only the chosen side, lane by lane. Sides without
    // effects are computed in every lane, as temporaries are, and selected.
    TIntermTyped* sides[] = {node->getTrueBlock()->getAsTyped(), node->getFalseBlock()->getAsTyped()};
    // A pure function's call (lowering_scope.cpp functionFacts) counts as no
    // effect; its assignments record only in the lanes that chose its side.
    if (!hasEffects(sides[0], &pureFunctions_) && !hasEffects(sides[1], &pureFunctions_)) {
        Value c = rvalue(node->getCondition());
        const bool guarded = recordable_ && (hasEffects(sides[0]) || hasEffects(sides[1]));
        const int outerGuard = recordGuard_;
        int chosen[2] = {outerGuard, outerGuard};
        if (guarded) {
            const int m = maskOf(*this, c);
            chosen[0] = temp();
            chosen[1] = temp();
            emit(Base::MaskAnd, BasicType::Bool, chosen[0], outerGuard, m);
            emit(Base::MaskAndNot, BasicType::Bool, chosen[1], outerGuard, m);
        }
        recordGuard_ = chosen[0];
        Value x = rvalue(sides[0]);
        recordGuard_ = chosen[1];
        Value y = rvalue(sides[1]);
        recordGuard_ = outerGuard;
        return select(c, x, y);
    }
    Value c = toTemps(rvalue(node->getCondition()));
    int entry = temp();
    emit(Base::Mov, BasicType::Int, entry, kExec);
    int m = temp();
    emit(Base::MaskFromBool, BasicType::Bool, m, c.regs[0]);
    emit(Base::MaskAnd, BasicType::Bool, kExec, entry, m);
    Value x = toTemps(rvalue(sides[0]));
    emit(Base::MaskAndNot, BasicType::Bool, kExec, entry, m);
    Value y = rvalue(sides[1]);
    emit(Base::Mov, BasicType::Int, kExec, entry);
    return select(c, x, y);
}

Value Lowerer::binary(TIntermBinary* node) {
    TOperator op = node->getOp();
    switch (op) {
        case EOpAssign: {
            LValue lv = lvalue(node->getLeft());
            Value v = rvalue(node->getRight());
            store(lv, v, node->getLoc(), unmasked_.count(node) == 0);
            // The assignment's value is the left side after the store (§5.8). The
            // right side's registers hold it unless the store wrote over them
            // (`a = (v = v.wzyx)`): then it is read back from the left side.
            for (int r : v.regs)
                if (mayWrite(lv, r, lv.locs.size())) return load(lv);
            return v;
        }
        case EOpIndexDirect: case EOpIndexIndirect: case EOpIndexDirectStruct: case EOpVectorSwizzle:
            return load(indexed(node));
        case EOpComma:
            rvalue(node->getLeft());
            return rvalue(node->getRight());
        case EOpLogicalAnd: case EOpLogicalOr:
            return logical(op, node);
        default: break;
    }
    if (TOperator arith = arithmeticOfAssign(op); arith != EOpNull) {
        LValue lv = lvalue(node->getLeft());
        Value current = load(lv);
        Value right = rvalue(node->getRight());
        Value result = arithmetic(arith, current, right, node->getLeft()->getType(), node->getLeft()->getType(),
                                  node->getRight()->getType(), node->getLoc());
        store(lv, result, node->getLoc(), unmasked_.count(node) == 0);
        return result;
    }
    Value a = rvalue(node->getLeft());
    Value b = rvalue(node->getRight());
    return arithmetic(op, a, b, node->getType(), node->getLeft()->getType(), node->getRight()->getType(),
                      node->getLoc());
}

Value Lowerer::unary(TIntermUnary* node) {
    TOperator op = node->getOp();
    TIntermTyped* operand = node->getOperand();
    auto each = [&](Base base, const Value& v, BasicType t) {
        Value r;
        for (int x : v.regs) {
            int d = temp();
            emit(base, t, d, x);
            r.regs.push_back(d);
            r.types.push_back(t);
        }
        return r;
    };
    switch (op) {
        case EOpNegative: { Value v = rvalue(operand); return each(Base::Neg, v, v.types.at(0)); }
        case EOpLogicalNot: case EOpVectorLogicalNot: return each(Base::BitNot, rvalue(operand), BasicType::Bool);
        case EOpBitwiseNot: { Value v = rvalue(operand); return each(Base::BitNot, v, v.types.at(0)); }
        case EOpPostIncrement: case EOpPostDecrement: case EOpPreIncrement: case EOpPreDecrement: {
            LValue lv = lvalue(operand);
            Value old = toTemps(load(lv));
            BasicType t = old.types.at(0);
            Base base = (op == EOpPostIncrement || op == EOpPreIncrement) ? Base::Add : Base::Sub;
            Value updated;
            for (int x : old.regs) {
                int d = temp();
                emit(base, t, d, x, constant(t, 1));
                updated.regs.push_back(d);
                updated.types.push_back(t);
            }
            store(lv, updated, node->getLoc());
            return (op == EOpPreIncrement || op == EOpPreDecrement) ? updated : old;
        }
        case EOpCopyObject: return rvalue(operand);
        case EOpDPdx: case EOpDPdxFine: case EOpDPdxCoarse:
            return each(Base::Ddx, rvalue(operand), BasicType::Float);
        case EOpDPdy: case EOpDPdyFine: case EOpDPdyCoarse:
            return each(Base::Ddy, rvalue(operand), BasicType::Float);
        case EOpFwidth: case EOpFwidthFine: case EOpFwidthCoarse:
            return each(Base::Fwidth, rvalue(operand), BasicType::Float);
        default: break;
    }
    if (isConversion(op)) return convertTo(rvalue(operand), basicTypeOf(node->getType()));
    if (node->isConstructor()) throw Unsupported("constructor form not supported", node->getLoc());
    return builtin(op, {operand}, node->getType(), node->getLoc(), nullptr);
}

Value Lowerer::construct(TIntermAggregate* node, const std::vector<Value>& args) {
    const TType& type = node->getType();
    std::vector<BasicType> outTypes;
    componentTypes(type, outTypes);
    std::vector<int> regs;
    std::vector<BasicType> types;
    for (const Value& a : args)
        for (int i = 0; i < a.size(); ++i) {
            regs.push_back(a.regs[size_t(i)]);
            types.push_back(a.types[size_t(i)]);
        }
    const BasicType t = basicTypeOf(type);
    std::vector<int> src;  // a register per output component (before conversion)
    std::vector<BasicType> srcTypes;
    if (type.isMatrix() && !type.isArray() && args.size() == 1 &&
        (args[0].size() == 1 || node->getSequence()[0]->getAsTyped()->getType().isMatrix())) {
        int cols = type.getMatrixCols(), rows = type.getMatrixRows();
        const TType& argType = node->getSequence()[0]->getAsTyped()->getType();
        int zero = constant(types[0], 0), one = constant(types[0], 1);
        for (int c = 0; c < cols; ++c)
            for (int r = 0; r < rows; ++r) {
                if (args[0].size() == 1) {  // mat(s): s on the diagonal, 0 elsewhere (§5.4.2)
                    src.push_back(c == r ? regs[0] : zero);
                } else {  // mat(m): m's overlap, the identity elsewhere
                    int ac = argType.getMatrixCols(), ar = argType.getMatrixRows();
                    src.push_back(c < ac && r < ar ? regs[size_t(c * ar + r)] : (c == r ? one : zero));
                }
                srcTypes.push_back(types[0]);
            }
    } else if (!type.isArray() && !type.isStruct() && regs.size() == 1 && outTypes.size() > 1) {
        src.assign(outTypes.size(), regs[0]);  // vecN(s): s in every component
        srcTypes.assign(outTypes.size(), types[0]);
    } else {
        if (regs.size() < outTypes.size()) throw Unsupported("constructor has too few components", node->getLoc());
        src.assign(regs.begin(), regs.begin() + long(outTypes.size()));
        srcTypes.assign(types.begin(), types.begin() + long(outTypes.size()));
    }
    (void)t;
    Value v;
    for (size_t i = 0; i < outTypes.size(); ++i) {
        int r = src[i];
        if (srcTypes[i] != outTypes[i]) {
            int d = temp();
            emit(Base::ConvertFrom, outTypes[i], d, r, 0, 0, srcTypes[i]);
            r = d;
        }
        v.regs.push_back(r);
        v.types.push_back(outTypes[i]);
    }
    return v;
}

Value Lowerer::builtin(TOperator op, std::vector<TIntermTyped*> args, const TType& resultType,
                       const TSourceLoc& loc, const TQualifierList* qualifiers) {
    BuiltinCall callInfo;
    callInfo.op = op;
    callInfo.line = loc.line;
    std::vector<LValue> outs(args.size());
    std::vector<Value> argValues;
    for (size_t i = 0; i < args.size(); ++i) {
        TStorageQualifier q = qualifiers && i < qualifiers->size() ? (*qualifiers)[i] : EvqIn;
        Value v;
        if (q == EvqOut || q == EvqInOut) {
            outs[i] = lvalue(args[i]);
            v = q == EvqInOut ? toTemps(load(outs[i])) : valueOfType(args[i]->getType(), false);
        } else {
            // The table reads an argument's components as consecutive registers:
            // a value already laid out so (a variable, a temporary vector) is passed as it is.
            v = rvalue(args[i]);
            bool consecutive = true;
            for (int c = 1; c < v.size(); ++c) {
                int r0 = v.regs[0], r = v.regs[size_t(c)];
                consecutive &= r0 >= 0 ? r == r0 + c : r == r0 - c;
            }
            if (!consecutive) v = toTemps(v);
        }
        callInfo.argShapes.push_back(shapeOf(args[i]->getType()));
        callInfo.argFirstRegister.push_back(v.regs.empty() ? 0 : v.regs[0]);
        argValues.push_back(v);
    }
    bool anyOut = false;
    for (const LValue& o : outs) anyOut |= !o.locs.empty();
    if (!anyOut)
        if (std::optional<Value> inlined = inlineBuiltin(op, argValues, resultType)) return *inlined;
    Value result;
    if (resultType.getBasicType() != EbtVoid) {
        result = valueOfType(resultType, false);
        callInfo.resultShape = shapeOf(resultType);
        callInfo.resultFirstRegister = result.regs[0];
    }
    for (const ValueShape& shape : callInfo.argShapes) callInfo.argTemplates.push_back(BuiltinArgument{shape, nullptr});
    callInfo.resultTemplate = BuiltinArgument{callInfo.resultShape, nullptr};
    program_.builtinCalls.push_back(callInfo);
    emit(Base::Builtin, BasicType::Float, 0, int(program_.builtinCalls.size()) - 1);
    for (size_t i = 0; i < args.size(); ++i)
        if (!outs[i].locs.empty()) store(outs[i], argValues[i], loc);
    return result;
}

Value Lowerer::aggregate(TIntermAggregate* node) {
    TOperator op = node->getOp();
    if (op == EOpFunctionCall) return call(node);
    if (op == EOpSequence) {
        statement(node);
        return {};
    }
    if (op == EOpComma) {
        // glslang's form of a call whose out arguments need a conversion (§6.1.1):
        // (tempReturn = f(tempArg), arg = float(tempArg), …, tempReturn), in order,
        // worth its last operand.
        // The copies back name the caller's arguments again (`value[i] = float(tempArg)`),
        // but an argument's place is fixed before the call: their l-values are taken
        // first, with any index held (the body may change i).
        TIntermSequence& parts = node->getSequence();
        std::vector<std::optional<LValue>> copyBackTo(parts.size());
        for (size_t k = 1; k < parts.size(); ++k) {
            TIntermBinary* copy = parts[k]->getAsBinaryNode();
            if (copy && copy->getOp() == EOpAssign) copyBackTo[k] = withIndexHeld(lvalue(copy->getLeft()));
        }
        Value last;
        for (size_t k = 0; k < parts.size(); ++k) {
            if (!copyBackTo[k]) {
                last = rvalue(parts[k]->getAsTyped());
                continue;
            }
            TIntermBinary* copy = parts[k]->getAsBinaryNode();
            last = rvalue(copy->getRight());
            store(*copyBackTo[k], last, copy->getLoc(), unmasked_.count(copy) == 0);
        }
        return last;
    }
    std::vector<TIntermTyped*> args;
    for (TIntermNode* n : node->getSequence()) args.push_back(n->getAsTyped());
    if (node->isConstructor()) {
        std::vector<Value> values;
        for (TIntermTyped* a : args) values.push_back(rvalue(a));
        return construct(node, values);
    }
    bool floating = !args.empty() && (args[0]->getBasicType() == EbtFloat || args[0]->getBasicType() == EbtDouble);
    switch (op) {
        // Built-ins glslang spells as operators: lessThan() … notEqual(), matrixCompMult().
        case EOpLessThan: case EOpGreaterThan: case EOpLessThanEqual: case EOpGreaterThanEqual:
        case EOpVectorEqual: case EOpVectorNotEqual: case EOpMul:
            return arithmetic(op, rvalue(args[0]), rvalue(args[1]), node->getType(), args[0]->getType(),
                              args[1]->getType(), node->getLoc());
        case EOpMod:
            if (!floating)
                return arithmetic(op, rvalue(args[0]), rvalue(args[1]), node->getType(), args[0]->getType(),
                                  args[1]->getType(), node->getLoc());
            break;
        default: break;
    }
    return builtin(op, args, node->getType(), node->getLoc(), &node->getQualifierList());
}

}  // namespace pl::shader::lowering
