#include "tests/harness/validation_check.h"

#include <gtest/gtest.h>

namespace texel::test {

std::unique_ptr<Context> openValidatedContext() {
    ContextOptions options;
    options.validation = true; // always: any validation message fails the test
    options.echoValidation = false;
    return std::make_unique<Context>(options);
}

void expectLayerSilent(ValidationLog& log, const std::string& when) {
    if (log.anyProblems()) {
        std::string text;
        for (const std::string& m : log.messages())
            text += "\n  " + m;
        ADD_FAILURE() << "validation layer reported " << log.count(ValidationLog::Error)
                      << " error(s), " << log.count(ValidationLog::Warning) << " warning(s) "
                      << when << ":" << text;
    }
    log.clear();
}

void closeValidatedContext(std::unique_ptr<Allocator>& allocator,
                           std::unique_ptr<Context>& context) {
    if (!context) return;
    // The log outlives the context: its last messages come from vkDestroyDevice and
    // vkDestroyInstance, inside ~Context.
    std::shared_ptr<ValidationLog> log = context->sharedValidationLog();
    log->clear();
    allocator.reset();
    context.reset();
    expectLayerSilent(*log, "while the suite's context was destroyed");
}

void closeValidatedContext(std::unique_ptr<Context>& context) {
    std::unique_ptr<Allocator> none;
    closeValidatedContext(none, context);
}

} // namespace texel::test
