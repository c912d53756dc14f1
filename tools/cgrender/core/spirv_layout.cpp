// Reads uniform block layouts and sampler bindings back from a SPIR-V module (see the header).
#include "core/spirv_layout.h"

#include <spirv/unified1/spirv.hpp>

#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>

namespace cgrender {

uint32_t UniformLeaf::elementOffset(int r, int c) const {
    // Cg row r is SPIR-V column r; component c within it.
    if (rows == 1) return offset + uint32_t(c) * 4;
    return rowMajor ? offset + uint32_t(c) * matrixStride + uint32_t(r) * 4
                    : offset + uint32_t(r) * matrixStride + uint32_t(c) * 4;
}

namespace {

struct TypeInfo {
    spv::Op op = spv::OpNop;
    std::vector<uint32_t> operands; // words after the result id
};

struct MemberInfo {
    std::string name;
    uint32_t offset = 0;
    uint32_t matrixStride = 16;
    bool rowMajor = false;
};

std::string literalString(const uint32_t* w, size_t n) {
    std::string s;
    for (size_t i = 0; i < n; ++i)
        for (int b = 0; b < 4; ++b) {
            char c = char((w[i] >> (8 * b)) & 0xff);
            if (!c) return s;
            s += c;
        }
    return s;
}

class Reader {
public:
    explicit Reader(const std::vector<uint32_t>& words) {
        if (words.size() < 5 || words[0] != spv::MagicNumber)
            throw std::runtime_error("not a SPIR-V module");
        for (size_t i = 5; i < words.size();) {
            uint32_t count = words[i] >> 16;
            auto op = spv::Op(words[i] & 0xffff);
            if (count == 0 || i + count > words.size())
                throw std::runtime_error("truncated SPIR-V instruction");
            record(op, &words[i + 1], count - 1);
            i += count;
        }
    }

    ModuleLayout layout() const {
        ModuleLayout out;
        for (auto& [var, info] : variables_) {
            auto [storage, pointee] = info;
            auto set = decoration(var, spv::DecorationDescriptorSet);
            auto binding = decoration(var, spv::DecorationBinding);
            if (storage == spv::StorageClassUniform &&
                hasDecoration(pointee, spv::DecorationBlock)) {
                UniformBlock block;
                block.set = set;
                block.binding = binding;
                flattenStruct(pointee, 0, "", block);
                for (auto& leaf : block.leaves) {
                    uint32_t end = leaf.elementOffset(leaf.rows - 1, leaf.columns - 1) + 4;
                    block.size = std::max(block.size, (end + 15) / 16 * 16);
                }
                out.blocks.push_back(std::move(block));
            } else if (storage == spv::StorageClassUniformConstant) {
                uint32_t t = pointee;
                uint32_t count = 1;
                bool isArray = false;
                while (type(t).op == spv::OpTypeArray) {
                    auto c = constants_.find(type(t).operands.at(1));
                    if (c == constants_.end() || c->second == 0 || c->second > 4096 / count)
                        throw std::runtime_error(
                            "sampler array length is not a constant in 1..4096");
                    count *= c->second;
                    isArray = true;
                    t = type(t).operands.at(0);
                }
                const TypeInfo& ti = type(t);
                // A combined image sampler, or a bare image that is a uniform texel buffer
                // (Dim Buffer, Sampled = 1: samplerBUF in cgc's SPIR-V). Other bare images
                // and separate samplers are not something cgc emits.
                bool texelBuffer = ti.op == spv::OpTypeImage && ti.operands.size() > 5 &&
                                   spv::Dim(ti.operands[1]) == spv::DimBuffer &&
                                   ti.operands[5] == 1;
                if (ti.op != spv::OpTypeSampledImage && !texelBuffer) continue;
                // glslang leaves a sampler the program never reads at binding 0, the uniform
                // block's: nothing reads it, so there is nothing to bind.
                if (!loaded_.count(var)) continue;
                const TypeInfo& image = texelBuffer ? ti : type(ti.operands.at(0));
                SamplerBinding s;
                s.name = name(var);
                s.set = set;
                s.binding = binding;
                s.count = count;
                s.isArray = isArray;
                switch (spv::Dim(image.operands.at(1))) {
                case spv::Dim1D:
                    s.dim = SamplerDim::Dim1D;
                    break;
                case spv::Dim2D:
                    s.dim = SamplerDim::Dim2D;
                    break;
                case spv::Dim3D:
                    s.dim = SamplerDim::Dim3D;
                    break;
                case spv::DimCube:
                    s.dim = SamplerDim::Cube;
                    break;
                case spv::DimRect:
                    s.dim = SamplerDim::Rect;
                    break;
                case spv::DimBuffer:
                    s.dim = SamplerDim::Buffer;
                    break;
                default:
                    s.dim = SamplerDim::Other;
                    break;
                }
                // OpTypeImage operands: sampled type, Dim, Depth, Arrayed, MS, Sampled, format.
                s.depth = image.operands.size() > 2 && image.operands[2] == 1;
                s.arrayed = image.operands.size() > 3 && image.operands[3] == 1;
                s.multisampled = image.operands.size() > 4 && image.operands[4] == 1;
                const TypeInfo& sampled = type(image.operands.at(0));
                if (sampled.op == spv::OpTypeInt && sampled.operands.size() > 1)
                    s.texel = sampled.operands[1] ? ScalarKind::Int : ScalarKind::UInt;
                out.samplers.push_back(s);
            }
        }
        return out;
    }

private:
    void record(spv::Op op, const uint32_t* w, size_t n) {
        switch (op) {
        case spv::OpName:
            if (n >= 2) names_[w[0]] = literalString(w + 1, n - 1);
            break;
        case spv::OpMemberName:
            if (n >= 3) members_[w[0]][w[1]].name = literalString(w + 2, n - 2);
            break;
        case spv::OpDecorate:
            if (n >= 2) decorations_[w[0]][spv::Decoration(w[1])] = n >= 3 ? w[2] : 1;
            break;
        case spv::OpMemberDecorate:
            if (n >= 3) {
                MemberInfo& m = members_[w[0]][w[1]];
                auto d = spv::Decoration(w[2]);
                if (d == spv::DecorationOffset && n >= 4) m.offset = w[3];
                if (d == spv::DecorationMatrixStride && n >= 4) m.matrixStride = w[3];
                if (d == spv::DecorationRowMajor) m.rowMajor = true;
            }
            break;
        case spv::OpTypeBool:
        case spv::OpTypeInt:
        case spv::OpTypeFloat:
        case spv::OpTypeVector:
        case spv::OpTypeMatrix:
        case spv::OpTypeArray:
        case spv::OpTypeStruct:
        case spv::OpTypeImage:
        case spv::OpTypeSampledImage:
            if (n >= 1) types_[w[0]] = {op, std::vector<uint32_t>(w + 1, w + n)};
            break;
        case spv::OpTypePointer:
            if (n >= 3) pointers_[w[0]] = {spv::StorageClass(w[1]), w[2]};
            break;
        case spv::OpConstant:
            if (n >= 3) constants_[w[1]] = w[2];
            break;
        case spv::OpLoad:
            if (n >= 3) loaded_.insert(w[2]);
            break;
        case spv::OpAccessChain:
        case spv::OpInBoundsAccessChain:
            if (n >= 3) loaded_.insert(w[2]);
            break;
        case spv::OpVariable:
            if (n >= 3) {
                auto p = pointers_.find(w[0]);
                if (p != pointers_.end()) variables_[w[1]] = p->second;
            }
            break;
        default:
            break;
        }
    }

    const TypeInfo& type(uint32_t id) const {
        auto it = types_.find(id);
        if (it == types_.end())
            throw std::runtime_error("SPIR-V type %" + std::to_string(id) + " missing");
        return it->second;
    }
    std::string name(uint32_t id) const {
        auto it = names_.find(id);
        return it == names_.end() ? "%" + std::to_string(id) : it->second;
    }
    bool hasDecoration(uint32_t id, spv::Decoration d) const {
        auto it = decorations_.find(id);
        return it != decorations_.end() && it->second.count(d);
    }
    uint32_t decoration(uint32_t id, spv::Decoration d) const {
        auto it = decorations_.find(id);
        if (it == decorations_.end()) return 0;
        auto jt = it->second.find(d);
        return jt == it->second.end() ? 0 : jt->second;
    }

    static ScalarKind scalarKind(const TypeInfo& t) {
        if (t.op == spv::OpTypeFloat) return ScalarKind::Float;
        if (t.op == spv::OpTypeBool) return ScalarKind::Bool;
        return t.operands.size() >= 2 && t.operands[1] ? ScalarKind::Int : ScalarKind::UInt;
    }

    void addLeaf(UniformBlock& block, UniformLeaf leaf) const {
        if (block.leaves.size() >= 4096)
            throw std::runtime_error("uniform block has more than 4096 leaves");
        block.leaves.push_back(std::move(leaf));
    }

    // A value of type `t` at `offset`, named `path`; `member` carries matrix decorations.
    void flatten(uint32_t t, uint32_t offset, const std::string& path, const MemberInfo& member,
                 UniformBlock& block) const {
        const TypeInfo& ti = type(t);
        UniformLeaf leaf;
        leaf.path = path;
        leaf.offset = offset;
        switch (ti.op) {
        case spv::OpTypeStruct:
            flattenStruct(t, offset, path + ".", block);
            return;
        case spv::OpTypeArray: {
            auto c = constants_.find(ti.operands.at(1));
            if (c == constants_.end()) throw std::runtime_error("array length is not a constant");
            uint32_t stride = decoration(t, spv::DecorationArrayStride);
            for (uint32_t i = 0; i < c->second; ++i)
                flatten(ti.operands.at(0), offset + i * stride,
                        path + "[" + std::to_string(i) + "]", member, block);
            return;
        }
        case spv::OpTypeMatrix: {
            const TypeInfo& column = type(ti.operands.at(0));
            leaf.rows = int(ti.operands.at(1));
            leaf.columns = int(column.operands.at(1));
            leaf.kind = scalarKind(type(column.operands.at(0)));
            leaf.matrixStride = member.matrixStride;
            leaf.rowMajor = member.rowMajor;
            break;
        }
        case spv::OpTypeVector:
            leaf.columns = int(ti.operands.at(1));
            leaf.kind = scalarKind(type(ti.operands.at(0)));
            break;
        case spv::OpTypeFloat:
        case spv::OpTypeInt:
        case spv::OpTypeBool:
            leaf.kind = scalarKind(ti);
            break;
        default:
            return; // not host-writable
        }
        addLeaf(block, std::move(leaf));
    }

    void flattenStruct(uint32_t st, uint32_t base, const std::string& prefix,
                       UniformBlock& block) const {
        const TypeInfo& ti = type(st);
        auto ms = members_.find(st);
        for (uint32_t i = 0; i < ti.operands.size(); ++i) {
            MemberInfo m;
            if (ms != members_.end() && ms->second.count(i)) m = ms->second.at(i);
            std::string memberName = m.name.empty() ? "_" + std::to_string(i) : m.name;
            flatten(ti.operands[i], base + m.offset, prefix + memberName, m, block);
        }
    }

    std::map<uint32_t, std::string> names_;

    std::set<uint32_t> loaded_; // variables read through OpLoad or an access chain
    std::map<uint32_t, std::map<uint32_t, MemberInfo>> members_;
    std::map<uint32_t, std::map<spv::Decoration, uint32_t>> decorations_;
    std::map<uint32_t, TypeInfo> types_;
    std::map<uint32_t, std::pair<spv::StorageClass, uint32_t>> pointers_;
    std::map<uint32_t, uint32_t> constants_;
    std::map<uint32_t, std::pair<spv::StorageClass, uint32_t>> variables_;
};

} // namespace

ModuleLayout readModuleLayout(const std::vector<uint32_t>& words) {
    return Reader(words).layout();
}

} // namespace cgrender
