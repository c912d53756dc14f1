// Parses the signature strings of builtins.def, each builtin's at its first use.
//
// Why lazily and per builtin: parsing the whole table on first use cost a cold cgc process
// about a fifth of compiling a book shader (docs/performance.md, "Process start"), and a
// program calls a handful of the 139 functions. The name index is sorted at compile time;
// an atomic pointer per entry keeps concurrent compiles (cgc -batch) safe (parsedBuiltin).
#include "builtins.h"

#include "ir.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdlib>
#include <iterator>
#include <stdexcept>
#include <string_view>
#include <utility>

namespace cgc::ir {

namespace {

struct RawBuiltin {
    BuiltinFn id;
    const char* name;
    BuiltinStages stages;
    const char* signatures;
};

constexpr BuiltinStages Any = BuiltinStages::Any;
[[maybe_unused]] constexpr BuiltinStages Vertex = BuiltinStages::Vertex;
constexpr BuiltinStages Fragment = BuiltinStages::Fragment;

constexpr RawBuiltin kRaw[] = {
#define CG_BUILTIN(id, name, stages, sigs) {BuiltinFn::id, name, stages, sigs},
#include "builtins.def"
#undef CG_BUILTIN
};

// A table bug (builtins.def), caught at first use.
[[noreturn]] void badTable() {
    std::abort();
}

// The `:role` of a texture parameter: a word, or one lane letter per lane of a Coords one.
void parseRole(std::string_view role, TypePattern& p) {
    static const std::pair<std::string_view, TextureRole> kWords[] = {
        {"depth_ref", TextureRole::DepthRef},
        {"ddx", TextureRole::Ddx},
        {"ddy", TextureRole::Ddy},
        {"level", TextureRole::Level},
        {"bias", TextureRole::Bias},
        {"offset", TextureRole::Offset},
        {"sample", TextureRole::Sample},
    };
    for (const auto& [word, r] : kWords)
        if (role == word) {
            p.role = r;
            p.texelOffset = r == TextureRole::Offset;
            return;
        }
    p.role = TextureRole::Coords;
    for (char c : role) {
        switch (c) {
        case '_':
            p.lanes.push_back(LaneRole::Unused);
            break;
        case 's':
            p.lanes.push_back(LaneRole::Coord);
            break;
        case 'a':
            p.lanes.push_back(LaneRole::ArrayIndex);
            break;
        case 'z':
            p.lanes.push_back(LaneRole::DepthRef);
            break;
        case 'Z':
            p.lanes.push_back(LaneRole::DepthRefIfShadow);
            break;
        case 'q':
            p.lanes.push_back(LaneRole::Divisor);
            break;
        case 'l':
            p.lanes.push_back(LaneRole::Level);
            break;
        case 'b':
            p.lanes.push_back(LaneRole::Bias);
            break;
        default:
            badTable();
        }
    }
    int size = p.dims == 0                                         ? 1
               : p.dims == 1 && p.dim[0] >= '1' && p.dim[0] <= '4' ? p.dim[0] - '0'
                                                                   : 0;
    if (size != static_cast<int>(p.lanes.size())) badTable();
}

TypePattern parseTypeOnly(std::string_view s);

// One pattern like `f`, `fN`, `ofN`, `f3`, `fRxC`, `s2D`, `v`, with an optional `:role`.
TypePattern parsePattern(std::string_view s) {
    size_t colon = s.find(':');
    TypePattern p = parseTypeOnly(s.substr(0, colon));
    if (colon != std::string_view::npos) parseRole(s.substr(colon + 1), p);
    return p;
}

TypePattern parseTypeOnly(std::string_view s) {
    TypePattern p;
    size_t i = 0;
    if (i < s.size() && s[i] == 'o') {
        p.isOut = true;
        ++i;
    }
    char base = i < s.size() ? s[i++] : 'v';
    switch (base) {
    case 'f':
        p.base = TypePattern::Base::Float;
        break;
    case 't':
        p.base = TypePattern::Base::Float;
        p.texel = true;
        break;
    case 'F':
    case 'h':
        p.base = TypePattern::Base::Float;
        p.floatKind = base;
        break;
    case 'i':
        p.base = TypePattern::Base::Int;
        break;
    case 'u':
        p.base = TypePattern::Base::UInt;
        break;
    case 'b':
        p.base = TypePattern::Base::Bool;
        break;
    case 's':
        p.base = TypePattern::Base::Sampler;
        p.sampler = std::string(s.substr(i));
        return p;
    default:
        p.base = TypePattern::Base::Void;
        return p;
    }
    std::string_view rest = s.substr(i);
    if (rest.empty()) return p;
    if (rest.size() == 3 && rest[1] == 'x') {
        p.dims = 2;
        p.dim[0] = rest[0];
        p.dim[1] = rest[2];
    } else {
        p.dims = 1;
        p.dim[0] = rest[0];
    }
    return p;
}

BuiltinSignature parseSignature(std::string_view s) {
    BuiltinSignature sig;
    size_t open = s.find('(');
    sig.result = parsePattern(s.substr(0, open));
    std::string_view params = s.substr(open + 1, s.size() - open - 2);
    while (!params.empty()) {
        size_t comma = params.find(',');
        sig.params.push_back(parsePattern(params.substr(0, comma)));
        if (comma == std::string_view::npos) break;
        params.remove_prefix(comma + 1);
    }
    return sig;
}

bool samePattern(const TypePattern& a, const TypePattern& b) {
    return a.base == b.base && a.dims == b.dims && a.dim[0] == b.dim[0] && a.dim[1] == b.dim[1] &&
           a.sampler == b.sampler && a.isOut == b.isOut && a.texelOffset == b.texelOffset &&
           a.floatKind == b.floatKind && a.texel == b.texel && a.role == b.role &&
           a.lanes == b.lanes;
}

// The TextureForm of an overload whose first parameter is a sampler: every other parameter
// must have a role (a table bug otherwise).
TextureForm deriveTextureForm(const BuiltinSignature& sig) {
    TextureForm f;
    f.dim = samplerDimFromName(sig.params[0].sampler);
    for (size_t i = 1; i < sig.params.size(); ++i) {
        const TypePattern& p = sig.params[i];
        int at = static_cast<int>(i);
        switch (p.role) {
        case TextureRole::None:
            badTable();
        case TextureRole::Coords: {
            if (f.coords >= 0) badTable();
            f.coords = at;
            f.fetch = p.base == TypePattern::Base::Int;
            std::vector<int> layer;
            for (size_t l = 0; l < p.lanes.size(); ++l) {
                int lane = static_cast<int>(l);
                switch (p.lanes[l]) {
                case LaneRole::Unused:
                    break;
                case LaneRole::Coord:
                    f.position.push_back(lane);
                    ++f.coordCount;
                    break;
                case LaneRole::ArrayIndex:
                    f.layerLane = lane;
                    break;
                case LaneRole::DepthRefIfShadow:
                    f.depthRefIfShadow = true;
                    [[fallthrough]];
                case LaneRole::DepthRef:
                    f.depthRefLane = lane;
                    break;
                case LaneRole::Divisor:
                    f.divisorLane = lane;
                    break;
                case LaneRole::Level:
                    f.levelLane = lane;
                    break;
                case LaneRole::Bias:
                    f.biasLane = lane;
                    break;
                }
            }
            if (f.layerLane >= 0) f.position.push_back(f.layerLane);
            break;
        }
        case TextureRole::DepthRef:
            f.depthRef = at;
            break;
        case TextureRole::Ddx:
            f.ddx = at;
            break;
        case TextureRole::Ddy:
            f.ddy = at;
            break;
        case TextureRole::Level:
            f.level = at;
            break;
        case TextureRole::Bias:
            f.bias = at;
            break;
        case TextureRole::Offset:
            f.offset = at;
            break;
        case TextureRole::Sample:
            f.sample = at;
            break;
        }
    }
    f.sizeQuery = f.coords < 0;
    if ((f.ddx < 0) != (f.ddy < 0)) badTable();
    return f;
}

// Links each overload ending in a texel offset to its twin without one (builtins.def lists
// both; a missing twin is a table bug, caught at first use).
void linkTexelOffsets(BuiltinInfo& info) {
    for (BuiltinSignature& sig : info.overloads) {
        if (sig.params.empty() || !sig.params.back().texelOffset) continue;
        for (size_t j = 0; j < info.overloads.size(); ++j) {
            const BuiltinSignature& base = info.overloads[j];
            if (base.params.size() + 1 != sig.params.size() ||
                !samePattern(base.result, sig.result))
                continue;
            bool same = true;
            for (size_t k = 0; k < base.params.size() && same; ++k)
                same = samePattern(base.params[k], sig.params[k]);
            if (same) sig.texelOffsetBase = static_cast<int>(j);
        }
        if (sig.texelOffsetBase < 0) badTable();
    }
}

constexpr size_t kBuiltinCount = std::size(kRaw);

// (name, index into kRaw), sorted by name.
constexpr auto kByName = [] {
    std::array<std::pair<std::string_view, size_t>, kBuiltinCount> a{};
    for (size_t i = 0; i < kBuiltinCount; ++i) a[i] = {kRaw[i].name, i};
    std::sort(a.begin(), a.end());
    return a;
}();

// Each entry's overloads are parsed on first use and published through an atomic pointer:
// threads that race both parse, one wins and the other's copy is dropped. (A std::once_flag
// per entry made every first use a futex wake-up system call: glibc's pthread_once wakes
// waiters unconditionally.) Never freed: the table lives as long as the process.
std::atomic<const BuiltinInfo*> lazyTable[kBuiltinCount];

const BuiltinInfo& parsedBuiltin(size_t index) {
    std::atomic<const BuiltinInfo*>& slot = lazyTable[index];
    if (const BuiltinInfo* known = slot.load(std::memory_order_acquire)) return *known;
    auto* fresh = new BuiltinInfo{kRaw[index].id, kRaw[index].name, kRaw[index].stages, {}};
    std::string_view sigs = kRaw[index].signatures;
    while (!sigs.empty()) {
        size_t sp = sigs.find(' ');
        std::string_view one = sigs.substr(0, sp);
        if (!one.empty()) {
            fresh->overloads.push_back(parseSignature(one));
            BuiltinSignature& sig = fresh->overloads.back();
            if (!sig.params.empty() && sig.params[0].base == TypePattern::Base::Sampler)
                sig.texture = deriveTextureForm(sig);
        }
        if (sp == std::string_view::npos) break;
        sigs.remove_prefix(sp + 1);
    }
    linkTexelOffsets(*fresh);
    const BuiltinInfo* expected = nullptr;
    if (slot.compare_exchange_strong(expected, fresh, std::memory_order_acq_rel)) return *fresh;
    delete fresh; // another thread published first
    return *expected;
}

} // namespace

const BuiltinInfo& builtinInfo(BuiltinFn fn) {
    size_t index = static_cast<size_t>(fn);
    if (index >= kBuiltinCount) throw std::out_of_range("builtinInfo: no such builtin");
    return parsedBuiltin(index);
}

const BuiltinInfo* findBuiltin(std::string_view name) {
    auto it =
        std::lower_bound(kByName.begin(), kByName.end(), name,
                         [](const auto& entry, std::string_view n) { return entry.first < n; });
    if (it == kByName.end() || it->first != name) return nullptr;
    return &parsedBuiltin(it->second);
}

BuiltinAlias findBuiltinAlias(std::string_view name) {
    BuiltinAlias a;
    if (name.size() < 3 || (name[0] != 'f' && name[0] != 'h' && name[0] != 'x') || name[1] < '1' ||
        name[1] > '4')
        return a;
    const BuiltinInfo* base = findBuiltin(name.substr(2));
    if (!base || base->overloads.empty()) return a;
    // Texture lookups only: a sampler argument and a float4 result in every overload.
    for (const BuiltinSignature& sig : base->overloads) {
        const TypePattern& r = sig.result;
        if (r.base != TypePattern::Base::Float || r.dims != 1 || r.dim[0] != '4') return a;
        if (sig.params.empty() || sig.params[0].base != TypePattern::Base::Sampler) return a;
    }
    a.base = base;
    a.kind = name[0];
    a.lanes = name[1] - '0';
    return a;
}

const char* builtinName(BuiltinFn fn) {
    return builtinInfo(fn).name;
}

std::string texelOffsetProblem(const Instruction& inst) {
    int i = texelOffsetOperand(inst.builtin(), inst.overload());
    if (i < 0 || size_t(i) >= inst.operands().size()) return {};
    const Value* v = inst.operand(size_t(i));
    if (v->valueKind() != Value::Kind::Constant)
        return "its texel offset is not a compile-time constant";
    for (double d : static_cast<const Constant*>(v)->components())
        if (d < kMinTexelOffset || d > kMaxTexelOffset)
            return "its texel offset is outside " + std::to_string(kMinTexelOffset) + ".." +
                   std::to_string(kMaxTexelOffset);
    return {};
}

int texelOffsetOperand(BuiltinFn fn, int overload) {
    const TextureForm* f = textureForm(fn, overload);
    return f ? f->offset : -1;
}

const TextureForm* textureForm(BuiltinFn fn, int overload) {
    const BuiltinInfo& info = builtinInfo(fn);
    if (overload < 0 || size_t(overload) >= info.overloads.size()) return nullptr;
    const std::optional<TextureForm>& f = info.overloads[size_t(overload)].texture;
    return f ? &*f : nullptr;
}

int findTextureOverload(BuiltinFn fn, bool compares, bool gradient, bool offset) {
    const BuiltinInfo& info = builtinInfo(fn);
    for (size_t i = 0; i < info.overloads.size(); ++i) {
        const std::optional<TextureForm>& f = info.overloads[i].texture;
        if (f && f->compares() == compares && f->gradient() == gradient &&
            (f->offset >= 0) == offset)
            return static_cast<int>(i);
    }
    return -1;
}

} // namespace cgc::ir
