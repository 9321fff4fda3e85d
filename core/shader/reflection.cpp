#include "shader/reflection.h"

#include <glslang/Include/Types.h>

namespace pl::shader {

using namespace glslang;

namespace {

ValueShape shapeOfLeaf(const TType& t) {
    if (t.isMatrix()) return {basicTypeOf(t), uint8_t(t.getMatrixCols()), uint8_t(t.getMatrixRows())};
    return {basicTypeOf(t), 1, uint8_t(t.getVectorSize())};
}

// Locations a type takes (GL 4.6 §11.1.1: a column or vector each; dvec3/dvec4 are not split here).
int locationsOf(const TType& t) {
    if (t.isArray()) return std::max(t.getOuterArraySize(), 1) * locationsOf(TType(t, 0));
    if (t.isStruct()) {
        int n = 0;
        for (const TTypeLoc& m : *t.getStruct()) n += locationsOf(*m.type);
        return n;
    }
    return t.isMatrix() ? t.getMatrixCols() : 1;
}

Qualifier interpolationOf(const TQualifier& q, const TType& t) {
    if (q.flat || t.getBasicType() != EbtFloat) return Qualifier::Flat;  // §4.5: integers are flat
    if (q.nopersp) return Qualifier::NoPerspective;
    return Qualifier::Smooth;  // smooth; centroid and sample are treated as smooth
}

void flatten(const TType& t, const std::string& name, int& reg, int location, const TQualifier& q,
             TBuiltInVariable builtIn, std::vector<ReflectedVariable>& out) {
    if (t.isArray()) {
        TType element(t, 0);
        int n = std::max(t.getOuterArraySize(), 1);
        for (int i = 0; i < n; ++i)
            flatten(element, name + "[" + std::to_string(i) + "]", reg,
                    location < 0 ? -1 : location + i * locationsOf(element), q, builtIn, out);
        return;
    }
    if (t.isStruct()) {
        bool anonymousBlock = t.getBasicType() == EbtBlock && name.rfind("anon@", 0) == 0;
        std::string prefix = t.getBasicType() == EbtBlock ? std::string(t.getTypeName().c_str()) : name;
        int memberLocation = location;
        for (const TTypeLoc& m : *t.getStruct()) {
            const TType& mt = *m.type;
            std::string memberName = anonymousBlock ? std::string(mt.getFieldName().c_str())
                                                    : prefix + "." + mt.getFieldName().c_str();
            const TQualifier& mq = t.getBasicType() == EbtBlock ? mt.getQualifier() : q;
            TBuiltInVariable mb = mt.getQualifier().builtIn != EbvNone ? mt.getQualifier().builtIn : builtIn;
            int loc = mt.getQualifier().hasLocation() ? int(mt.getQualifier().layoutLocation) : memberLocation;
            flatten(mt, memberName, reg, loc, mq, mb, out);
            if (memberLocation >= 0) memberLocation = loc + locationsOf(mt);
        }
        return;
    }
    ReflectedVariable v;
    v.name = name;
    v.shape = shapeOfLeaf(t);
    v.firstRegister = reg;
    v.location = location;
    v.interpolation = interpolationOf(q, t);
    v.interpolationDeclared = q.smooth || q.flat || q.nopersp;
    v.builtIn = builtIn;
    out.push_back(v);
    reg += componentCount(t);
}

}  // namespace

std::vector<ReflectedVariable> leavesOf(const GlobalSymbol& symbol) {
    std::vector<ReflectedVariable> out;
    int reg = symbol.firstRegister;
    const TQualifier& q = symbol.type->getQualifier();
    flatten(*symbol.type, symbol.name, reg, q.hasLocation() ? int(q.layoutLocation) : -1, q, q.builtIn, out);
    for (ReflectedVariable& v : out) {
        v.staticallyUsed = symbol.staticallyUsed;
        v.written = symbol.written;
    }
    return out;
}

}  // namespace pl::shader
