// The identity check behind "an output never replaces an input" (engine/io/output_files.h):
// in a tool's run every file a loader read is remembered by identity, and OutputBatch refuses to
// stage over it even when the tool did not name it; a file that was read and then deleted is
// forgotten, so a new file that happens to get its inode is written.
#include "engine/core/error.h"
#include "engine/core/input_file.h"
#include "engine/io/load_image.h"
#include "engine/io/output_files.h"
#include "engine/io/save_image.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace texel {
namespace {

namespace fs = std::filesystem;

class OutputIsNotInputUnit : public ::testing::Test {
  protected:
    void SetUp() override {
        dir = fs::temp_directory_path() /
              ("texel_unit_io_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir);
        saveImage(dir / "in.png", ImageData::make(4, 4, 4, PixelType::U8, ColorSpace::SRGB));
        rememberInputFilesRead(true); // as a tool's run does (runTool)
    }
    void TearDown() override {
        rememberInputFilesRead(false);
        fs::remove_all(dir);
    }
    fs::path dir;
};

TEST_F(OutputIsNotInputUnit, StagingOverAFileALoaderReadIsRefused) {
    loadImage(dir / "in.png", {});
    OutputBatch batch;
    fs::create_hard_link(dir / "in.png", dir / "alias.png");
    for (const fs::path& target : {dir / "in.png", dir / "." / "in.png", dir / "alias.png"}) {
        try {
            batch.stage(target);
            ADD_FAILURE() << "staged over the input " << target;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("an image file"), std::string::npos) << e.what();
        }
    }
}

TEST_F(OutputIsNotInputUnit, NamedInputsAreComparedByIdentity) {
    fs::create_symlink(dir / "in.png", dir / "link.png");
    EXPECT_THROW(checkOutputsAreNotInputs({{"-o", dir / "link.png"}}, {{"t", dir / "in.png"}}),
                 InputError);
    EXPECT_NO_THROW(checkOutputsAreNotInputs({{"-o", dir / "new.png"}}, {{"t", dir / "in.png"}}));
}

TEST_F(OutputIsNotInputUnit, AnInputThatIsGoneIsForgotten) {
    loadImage(dir / "in.png", {});
    fs::remove(dir / "in.png");
    // Whatever inode the new file gets, it is not the file that was read.
    std::ofstream(dir / "new.png") << "x";
    EXPECT_NO_THROW(checkOutputsAreNotInputs({{"-o", dir / "new.png"}}, {}));
}

} // namespace
} // namespace texel
