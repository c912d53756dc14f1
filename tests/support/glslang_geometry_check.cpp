// Design note: the geometry stage's copy of glslang_check.cpp's parse and interface walk.
// Kept apart so the vertex/fragment helper (used by every test) stays as it is; the
// differences are the stage (EShLangGeometry) and the per-vertex input arrays, whose
// element type is what the vertex shader's output must be.
#include "glslang_geometry_check.h"

#include <glslang/Include/Types.h>
#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include <memory>
#include <vector>

namespace cgc::test {
namespace {

void initializeOnce() {
    static const bool initialized = glslang::InitializeProcess();
    (void)initialized;
}

std::unique_ptr<glslang::TShader> parse(EShLanguage stage, const char* what,
                                        const std::string& source, std::string& log) {
    initializeOnce();
    auto shader = std::make_unique<glslang::TShader>(stage);
    const char* text = source.c_str();
    const int length = static_cast<int>(source.size());
    shader->setStringsWithLengthsAndNames(&text, &length, &what, 1);
    shader->setEnvInput(glslang::EShSourceGlsl, stage, glslang::EShClientNone, 0);
    shader->setEnvClient(glslang::EShClientNone, static_cast<glslang::EShTargetClientVersion>(0));
    shader->setEnvTarget(glslang::EShTargetNone, static_cast<glslang::EShTargetLanguageVersion>(0));
    if (!shader->parse(GetDefaultResources(), 110, ENoProfile, false, false, EShMsgDefault)) {
        log += std::string(what) + " shader: compilation failed:\n" + shader->getInfoLog();
        return nullptr;
    }
    return shader;
}

struct Variable {
    std::string name;
    const glslang::TType* type = nullptr;
    int location = -1;
    bool used = false;
};

class Collector : public glslang::TIntermTraverser {
public:
    Collector(glslang::TStorageQualifier storage, std::vector<Variable>& out)
        : storage_(storage), out_(out) {}
    bool declarations = false;
    void visitSymbol(glslang::TIntermSymbol* node) override {
        const glslang::TType& type = node->getType();
        const glslang::TQualifier& q = type.getQualifier();
        std::string name = node->getName().c_str();
        if (q.storage != storage_ || q.builtIn != glslang::EbvNone || name.rfind("gl_", 0) == 0)
            return;
        Variable* v = nullptr;
        for (Variable& e : out_)
            if (e.name == name) v = &e;
        if (!v) {
            out_.push_back({name, &type, -1, false});
            v = &out_.back();
        }
        if (declarations)
            v->type = &type;
        else
            v->used = true;
        if (q.hasLocation()) v->location = static_cast<int>(q.layoutLocation);
    }

private:
    glslang::TStorageQualifier storage_;
    std::vector<Variable>& out_;
};

std::vector<Variable> collect(const glslang::TShader& shader, glslang::TStorageQualifier s) {
    std::vector<Variable> vars;
    const glslang::TIntermediate* im = shader.getIntermediate();
    if (!im || !im->getTreeRoot()) return vars;
    Collector c(s, vars);
    glslang::TIntermAggregate* globals = im->getTreeRoot()->getAsAggregate();
    if (!globals) return vars;
    for (TIntermNode* child : globals->getSequence()) {
        if (!child) continue;
        const glslang::TIntermAggregate* a = child->getAsAggregate();
        c.declarations = a && a->getOp() == glslang::EOpLinkerObjects;
        child->traverse(&c);
    }
    return vars;
}

std::string typeText(const glslang::TType& t) {
    return t.getCompleteString(true, false, false).c_str();
}

const Variable* match(const std::vector<Variable>& outputs, const Variable& input) {
    for (const Variable& o : outputs)
        if (o.name == input.name) return &o;
    if (input.location >= 0)
        for (const Variable& o : outputs)
            if (o.location == input.location) return &o;
    return nullptr;
}

std::string checkInterfaces(const glslang::TShader& vs, const glslang::TShader& gs,
                            const glslang::TShader& fs) {
    std::string out;
    std::vector<Variable> vertexOut = collect(vs, glslang::EvqVaryingOut);
    std::vector<Variable> geometryIn = collect(gs, glslang::EvqVaryingIn);
    std::vector<Variable> geometryOut = collect(gs, glslang::EvqVaryingOut);
    std::vector<Variable> fragmentIn = collect(fs, glslang::EvqVaryingIn);
    for (const Variable& in : geometryIn) {
        const Variable* o = match(vertexOut, in);
        if (!o) {
            if (in.used)
                out += "geometry input '" + in.name +
                       "' has no vertex output of that name or "
                       "location\n";
            continue;
        }
        glslang::TType element(*in.type, 0);
        if (!in.type->isArray() || element != *o->type)
            out += "geometry input '" + in.name + "' (" + typeText(*in.type) +
                   ") does not match vertex output '" + o->name + "' (" + typeText(*o->type) +
                   ")\n";
    }
    for (const Variable& in : fragmentIn) {
        const Variable* o = match(geometryOut, in);
        if (!o) {
            if (in.used)
                out += "fragment input '" + in.name +
                       "' has no geometry output of that name or "
                       "location\n";
            continue;
        }
        if (*o->type != *in.type)
            out += "fragment input '" + in.name + "' (" + typeText(*in.type) +
                   ") does not match geometry output '" + o->name + "' (" + typeText(*o->type) +
                   ")\n";
    }
    return out;
}

} // namespace

GlslCheckResult compileGeometryGlsl(const std::string& source) {
    GlslCheckResult r;
    auto shader = parse(EShLangGeometry, "geometry", source, r.log);
    if (shader) {
        glslang::TProgram program;
        program.addShader(shader.get());
        r.ok = program.link(EShMsgDefault);
        if (!r.ok) r.log += std::string("geometry shader: link failed:\n") + program.getInfoLog();
    }
    if (!r.ok && r.log.empty()) r.log = "glslang reported a failure without a message\n";
    return r;
}

GlslCheckResult linkGlslWithGeometry(const std::string& vertexSource,
                                     const std::string& geometrySource,
                                     const std::string& fragmentSource) {
    GlslCheckResult r;
    auto vs = parse(EShLangVertex, "vertex", vertexSource, r.log);
    auto gs = parse(EShLangGeometry, "geometry", geometrySource, r.log);
    auto fs = parse(EShLangFragment, "fragment", fragmentSource, r.log);
    if (vs && gs && fs) {
        std::string interface = checkInterfaces(*vs, *gs, *fs);
        glslang::TProgram program;
        program.addShader(vs.get());
        program.addShader(gs.get());
        program.addShader(fs.get());
        bool linked = program.link(EShMsgDefault);
        if (!linked) r.log += std::string("program: link failed:\n") + program.getInfoLog();
        if (!interface.empty()) r.log += "program: interface check failed:\n" + interface;
        r.ok = linked && interface.empty();
    }
    if (!r.ok && r.log.empty()) r.log = "glslang reported a failure without a message\n";
    return r;
}

} // namespace cgc::test
