#include "engine/render/pipeline_count.h"

#include "engine/core/error.h"

#include <atomic>

namespace texel {
namespace {

std::atomic<uint64_t> created{0};
thread_local const char* forbiddenIn = nullptr;

} // namespace

uint64_t pipelinesCreated() {
    return created.load();
}

NoPipelineCreation::NoPipelineCreation(const char* where) : previous_(forbiddenIn) {
    forbiddenIn = where;
}

NoPipelineCreation::~NoPipelineCreation() {
    forbiddenIn = previous_;
}

void notePipelineCreation(const std::string& name) {
    if (forbiddenIn)
        throw Error("pipeline '" + name + "' would be created during " + forbiddenIn +
                    " (prepare() must create every variant a frame uses)");
    ++created;
}

} // namespace texel
