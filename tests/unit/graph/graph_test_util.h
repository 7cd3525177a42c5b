#pragma once
// Small helpers for the render-graph unit tests (no device needed).
#include "engine/core/error.h"
#include "engine/graph/render_graph.h"

#include <gtest/gtest.h>

#include <string>

namespace texel::test {

inline ImageDesc colorDesc(uint32_t size = 64, uint32_t mips = 1) {
    ImageDesc d;
    d.width = d.height = size;
    d.mipLevels = mips;
    return d;
}

// Execute functions are never run in these tests.
inline auto noExecute() {
    return [](const PassResources&, const auto&, VkCommandBuffer) {};
}

struct Out {
    ImageHandle image;
    BufferHandle buffer;
};

// A pass whose setup is `setup(PassBuilder&, Out&)`.
template <class Setup>
const Out& pass(RenderGraph& graph, const std::string& name, PassKind kind, Setup&& setup) {
    return graph.addPass<Out>(name, kind, std::forward<Setup>(setup), noExecute());
}

// Index of the kept pass called `name`, or -1.
inline int passIndex(const RenderGraph& graph, const std::string& name) {
    const auto& passes = graph.passes();
    for (size_t i = 0; i < passes.size(); ++i)
        if (passes[i].name == name) return int(i);
    return -1;
}

// Runs `fn`, expecting texel::Error whose message contains every string in `parts`.
template <class Fn> void expectError(Fn&& fn, std::initializer_list<std::string> parts) {
    try {
        fn();
        ADD_FAILURE() << "expected texel::Error";
    } catch (const Error& e) {
        const std::string message = e.what();
        for (const std::string& p : parts)
            EXPECT_NE(message.find(p), std::string::npos)
                << "'" << p << "' missing from: " << message;
    }
}

} // namespace texel::test
