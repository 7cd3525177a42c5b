#pragma once
// Pipeline creations, counted and refused where a frame is being built or recorded: "no
// pipeline is compiled on a frame's path" is then a checked property. createGraphicsPipeline
// and createComputePipeline call notePipelineCreation first.
#include <cstdint>
#include <string>

namespace texel {

// Pipelines created by this process so far (every thread).
uint64_t pipelinesCreated();

// While one is alive on a thread, creating a pipeline on that thread is an Error naming the
// pipeline and `where` (a technique whose prepare() missed a variant), not a slow frame.
class NoPipelineCreation {
  public:
    explicit NoPipelineCreation(const char* where);
    ~NoPipelineCreation();
    NoPipelineCreation(const NoPipelineCreation&) = delete;
    NoPipelineCreation& operator=(const NoPipelineCreation&) = delete;

  private:
    const char* previous_;
};

void notePipelineCreation(const std::string& name);

} // namespace texel
