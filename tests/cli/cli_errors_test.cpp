// texel-render's contract for bad input: exit code 2, exactly one line on stderr naming what is
// at fault, and no output file (not even a partial one). Runs the real binary.

#include "engine/io/save_image.h"

#include "tests/cli/tool_run.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

using texel::test::lineCount;
using texel::test::runTexelRender;
using CliRun = texel::test::ToolRun;

class CliErrors : public ::testing::Test {
  protected:
    void SetUp() override {
        dir = fs::temp_directory_path() /
              ("texel_cli_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir);
        out = dir / "out.png";
    }
    void TearDown() override { fs::remove_all(dir); }

    fs::path write(const std::string& name, const std::string& content) {
        std::ofstream(dir / name, std::ios::binary) << content;
        return dir / name;
    }
    // A one-mesh scene using `texture`.
    fs::path sceneWithTexture(const fs::path& texture) {
        return write("scene.toml", "[[mesh]]\nshape = \"plane\"\n[mesh.material]\ntexture = \"" +
                                       texture.string() +
                                       "\"\n[output]\nwidth = 64\nheight = 64\n");
    }
    // Expects exit 2, one line mentioning `mention`, no output file left behind.
    void expectInputError(const std::string& args, const std::string& mention) {
        const CliRun r = runTexelRender(args + " -o " + out.string());
        std::printf("[ stderr   ] %s", r.stderrText.c_str());
        EXPECT_EQ(r.exitCode, 2) << r.stderrText;
        EXPECT_EQ(lineCount(r.stderrText), 1u) << r.stderrText;
        EXPECT_NE(r.stderrText.find(mention), std::string::npos)
            << "message should name " << mention;
        EXPECT_FALSE(fs::exists(out)) << "an output file was written";
        for (const auto& e : fs::directory_iterator(dir))
            EXPECT_EQ(e.path().string().find("out.png"), std::string::npos)
                << "leftover " << e.path();
    }

    fs::path dir, out;
};

TEST_F(CliErrors, MissingSceneFile) {
    expectInputError((dir / "nope.toml").string(), "nope.toml");
}

TEST_F(CliErrors, UnknownSceneKey) {
    const fs::path scene = write("bad.toml", "[camera]\nfovv = 40\n");
    expectInputError(scene.string(), "fovv");
}

TEST_F(CliErrors, UnknownTechnique) {
    expectInputError("quad --technique nonesuch", "nonesuch");
}

// Per-mesh techniques: the unknown name, and a parameter the mesh's technique does not take,
// are named with their mesh and key.
TEST_F(CliErrors, UnknownMeshTechnique) {
    expectInputError("compose --set mesh.1.material.technique=nonesuch",
                     "'mesh.1.material.technique': unknown technique 'nonesuch'");
}

TEST_F(CliErrors, ParameterOfAnotherTechnique) {
    // facets_view belongs to facets; mesh 0 is drawn by forward.
    expectInputError("compose --set mesh.0.material.facets_view=normals",
                     "'mesh.0.material.facets_view' is not a parameter of technique 'forward'");
}

TEST_F(CliErrors, BadTechniqueParameterValue) {
    expectInputError("compose --set mesh.3.material.facets_view=sideways",
                     "'mesh.3.material.facets_view' must be one of lit, normals");
}

TEST_F(CliErrors, MisspeltMaterialKey) {
    expectInputError("quad --set material.filtr=nearest", "'mesh.0.material.filtr'");
}

// Bump mapping needs Pu, Pv from the mesh's uv: an OBJ without texture coordinates is refused,
// naming the mesh (it would otherwise draw NaN normals).
TEST_F(CliErrors, BumpOnObjWithoutUv) {
    write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const fs::path scene = write("bump.toml", "[[mesh]]\nfile = \"tri.obj\"\n[mesh.material]\n"
                                              "technique = \"bump\"\n[output]\nwidth = 32\n"
                                              "height = 32\n");
    expectInputError(scene.string(), "'mesh.0': technique 'bump' needs the mesh's uv");
}

// The planar mirror takes any planar mesh: a bent OBJ (one corner of a quad lifted) or a
// built-in shape that is not flat is refused, naming the mesh and how far it strays.
TEST_F(CliErrors, MirrorOnABentMesh) {
    write("bent.obj", "v -1 -1 0\nv 1 -1 0\nv 1 1 0.1\nv -1 1 0\nf 1 2 3\nf 1 3 4\n");
    const fs::path scene = write("mirror.toml", "[[mesh]]\nfile = \"bent.obj\"\n[mesh.material]\n"
                                                "technique = \"mirror\"\n[output]\nwidth = 32\n"
                                                "height = 32\n");
    expectInputError(scene.string(), "'mesh.0' (bent.obj): technique 'mirror' needs a planar "
                                     "mesh: its vertices lie up to 0.02498");
    expectInputError("quad --technique mirror --set mesh.0.shape=cube",
                     "'mesh.0' (cube): technique 'mirror' needs a planar mesh");
}

// Environment map + bump map: the environment it reflects must be there, and (as for bump) the
// mesh's uv.
TEST_F(CliErrors, EmbmNeedsEnvironmentAndUv) {
    expectInputError("quad --technique embm",
                     "'mesh.0': technique 'embm' reflects the scene's environment, and the scene "
                     "has no [environment]");
    write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    // An 8 x 4 lat-long, blue: a flat (not run-length) Radiance HDR file.
    std::string sky = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 4 +X 8\n";
    for (int i = 0; i < 32; ++i)
        sky += std::string("\x00\x00\x80\x81", 4);
    write("sky.hdr", sky);
    const fs::path scene = write("embm.toml", "[environment]\nfile = \"sky.hdr\"\n[[mesh]]\n"
                                              "file = \"tri.obj\"\n[mesh.material]\n"
                                              "technique = \"embm\"\n[output]\nwidth = 32\n"
                                              "height = 32\n");
    expectInputError(scene.string(), "'mesh.0': technique 'embm' needs the mesh's uv");
}

// A bad environment (issue 19: faces of different sizes, a non-square face, a missing face, a
// cross whose aspect is not 3:4 or 4:3, an unreadable file) is exit 2 with one line naming the
// file, and no output. The scene's checks (a missing face) come before any device exists; the
// images' sizes and texels are checked when the environment is decoded, on the renderer's way
// up (engine/render/environment_source.cpp). The same messages are unit-tested in
// tests/unit/render/environment_source_test.cpp; this is the tool's contract for them.
TEST_F(CliErrors, BadEnvironmentNamesTheFile) {
    const auto image = [&](const std::string& name, uint32_t w, uint32_t h) {
        texel::saveImage(dir / name, texel::ImageData::make(w, h, 4, texel::PixelType::U8,
                                                            texel::ColorSpace::SRGB));
        return dir / name;
    };
    const auto scene = [&](const std::string& environment) {
        return write("env.toml", "[environment]\n" + environment +
                                     "\n[[mesh]]\nshape = \"sphere\"\n[mesh.material]\n"
                                     "technique = \"envmap\"\n[output]\nwidth = 32\nheight = 32\n")
            .string();
    };
    const auto faces = [&](const std::string& prefix, const std::array<uint32_t, 6>& widths,
                           const std::array<uint32_t, 6>& heights) {
        static const char* const names[6] = {"posx", "negx", "posy", "negy", "posz", "negz"};
        for (size_t f = 0; f < 6; ++f)
            image(prefix + names[f] + ".png", widths[f], heights[f]);
        return "faces_from = \"" + (dir / prefix).string() + "\"";
    };
    // Faces of different sizes: the first that differs from +x is named.
    expectInputError(scene(faces("sizes_", {8, 8, 8, 16, 8, 8}, {8, 8, 8, 16, 8, 8})),
                     "sizes_negy.png: a cube face must have the size of the others");
    // A face that is not square.
    expectInputError(scene(faces("oblong_", {8, 8, 8, 8, 8, 8}, {8, 8, 6, 8, 8, 8})),
                     "oblong_posy.png: a cube face must be square; this one is 8x6");
    // A missing face: five of the six files.
    for (const char* name : {"posx", "negx", "posy", "negy", "posz"})
        image(std::string("five_") + name + ".png", 8, 8);
    expectInputError(scene("faces_from = \"" + (dir / "five_").string() + "\""), "five_negz");
    // A single image neither 2:1 nor a 4:3 / 3:4 cross.
    expectInputError(scene("file = \"" + image("odd.png", 30, 24).string() + "\""),
                     "odd.png: an environment image must be a 2:1 latitude-longitude map or a "
                     "4:3 / 3:4 cross of square faces; this one is 30x24");
    // A tall image that is not a 3:4 vertical cross (2:3).
    expectInputError(scene("file = \"" + image("tall.png", 24, 36).string() + "\""),
                     "tall.png: an environment image must be");
    // An unreadable file: a PNG signature, then garbage; and one face of six unreadable.
    const fs::path broken =
        write("broken.png", std::string("\x89PNG\r\n\x1a\n", 8) + std::string(200, 'x'));
    expectInputError(scene("file = \"" + broken.string() + "\""), "broken.png");
    faces("bad_", {8, 8, 8, 8, 8, 8}, {8, 8, 8, 8, 8, 8});
    write("bad_posz.png", std::string("\x89PNG\r\n\x1a\n", 8) + std::string(200, 'x'));
    expectInputError(scene("faces_from = \"" + (dir / "bad_").string() + "\""), "bad_posz.png");
}

// A height image is checked like a texture: a missing file before any device exists, a corrupt
// one when it is decoded, each one line naming the key or the file.
TEST_F(CliErrors, BumpHeightImageMissingOrCorrupt) {
    expectInputError(
        "bump --set mesh.0.material.height=" + (dir / "none.png").string(),
        "'mesh.0.material.height' must be one of sine, dome, box, solid or an image file");
    const fs::path corrupt = write("corrupt.png", "not a png at all");
    expectInputError("bump --set mesh.0.material.height=" + corrupt.string(), "corrupt.png");
}

// Solid textures (issue 20): a bad octave count, a volume over the limit or a beta out of its
// range is one line naming the key, exit 2, before any device work (ParamDecl's range: 1..16
// octaves, 2..256 texels a side of a baked volume, well within lavapipe's 3D image limit;
// SolidVolumeBaker::plan checks the device's maxImageDimension3D as well, before the upload
// records anything; beta 0..5).
TEST_F(CliErrors, SolidTextureParametersNameTheKey) {
    expectInputError("wood-teapot --set mesh.0.material.solid_octaves=0",
                     "'mesh.0.material.solid_octaves'");
    expectInputError("wood-teapot --set mesh.0.material.solid_octaves=17",
                     "'mesh.0.material.solid_octaves'");
    expectInputError("wood-teapot --set mesh.0.material.solid_eval=baked "
                     "--set mesh.0.material.solid_resolution=4096",
                     "'mesh.0.material.solid_resolution'");
    expectInputError("wood-teapot --set mesh.1.material.height=solid", "'mesh.1.material.height'");
    // checker3d is piecewise constant: no gradient, so no height.
    expectInputError("quad --technique bump --set mesh.0.material.texture=checker3d "
                     "--set mesh.0.material.height=solid",
                     "material.height 'solid' is the material's solid texture");
    // The 1/f^beta fields: beta in [0, 5], a 2D field's side in 16..4096 (the device's 2D limit,
    // 16384 here, is checked at plan time too), a baked precision by name.
    expectInputError("fourier --set mesh.2.material.spectral_beta=5.5",
                     "'mesh.2.material.spectral_beta' must be between 0 and 5");
    expectInputError("fourier --set mesh.3.material.spectral_beta=-0.5",
                     "'mesh.3.material.spectral_beta' must be between 0 and 5");
    expectInputError("fourier --set mesh.2.material.spectral_size=8192",
                     "'mesh.2.material.spectral_size'");
    expectInputError("wood-teapot --set mesh.0.material.solid_eval=baked "
                     "--set mesh.0.material.solid_precision=float",
                     "'mesh.0.material.solid_precision'");
}

// Decals (docs/scene.md "[[decal]]"): the key at fault is named, for the loader's checks and for
// placing the decal on its mesh (which needs the mesh).
TEST_F(CliErrors, DecalUnknownMesh) {
    expectInputError("detail-methods --set decal.0.mesh=9", "'decal.0.mesh' names no mesh: 9");
}

TEST_F(CliErrors, DecalZeroSize) {
    expectInputError("detail-methods --set decal.1.size=[0.5,0]", "'decal.1.size'");
}

TEST_F(CliErrors, DecalNonFiniteRotation) {
    expectInputError("detail-methods --set decal.0.rotate=nan", "'decal.0.rotate'");
}

TEST_F(CliErrors, DecalUvOffTheMesh) {
    expectInputError("detail-methods --set decal.0.uv=[1.5,0.5]", "'decal.0.uv'");
}

TEST_F(CliErrors, DecalWithoutMesh) {
    const fs::path scene = write("decal.toml", "[[mesh]]\nshape = \"plane\"\n[[decal]]\n"
                                               "size = [0.5, 0.5]\n[output]\nwidth = 32\n"
                                               "height = 32\n");
    expectInputError(scene.string(), "'decal.0' needs 'mesh'");
}

// Normal mapping's input errors: a rotated map (its xy would need rotating into T, B), a green
// convention that does not exist, a normal map that does not decode.
TEST_F(CliErrors, NormalMappingBadInput) {
    expectInputError("normal --set mesh.1.material.uv_rotate=30", "'mesh.1': technique 'normal'");
    expectInputError("normal --set mesh.1.material.normal_green=up", "normal_green");
    write("bad.png", "not an image\n");
    expectInputError("normal --set mesh.1.material.normal_map=" + (dir / "bad.png").string(),
                     "bad.png");
}

// Pattern images (decals and technique pattern): a missing file is refused when the scene
// loads, one that does not decode when it is loaded; either way one line naming the key.
TEST_F(CliErrors, PatternImageBadInput) {
    write("bad.png", "not an image\n");
    const std::string bad = (dir / "bad.png").string();
    expectInputError("detail-methods --set decal.0.pattern=" + (dir / "none.png").string(),
                     "'decal.0.pattern' must be one of solid, dome, box or an image file");
    expectInputError("detail-methods --set decal.0.pattern=" + bad, "'decal.0.pattern': ");
    expectInputError("detail-methods --set decal.9.pattern=" + bad, "'decal.9.pattern': ");
    expectInputError("detail-methods --set mesh.2.material.pattern=" + bad,
                     "'mesh.2.material.pattern': ");
    expectInputError(
        "detail-methods --set decal.0.outline=traced --set decal.0.outline_threshold=1",
        "'decal.0.outline_threshold' must be in [0, 1)");
    expectInputError("detail-methods --set decal.0.outline_tolerance=-1",
                     "'decal.0.outline_tolerance' must be between 0 and 64");
}

TEST_F(CliErrors, DisplacementBadInput) {
    expectInputError("displacement-plane --set material.tess_edge_pixels=0",
                     "'mesh.0.material.tess_edge_pixels' must be between 0.25 and 1000");
    expectInputError("displacement-plane --set material.height_scale=nan",
                     "'mesh.0.material.height_scale' must be finite");
    expectInputError("displacement-plane --set material.height_scale=inf",
                     "'mesh.0.material.height_scale' must be finite");
    expectInputError("displacement-plane --set material.tess_error_pixels=-0.5",
                     "'mesh.0.material.tess_error_pixels' must be between 0 and 100");
    expectInputError("displacement-plane --set material.tess_error_pixels=nan",
                     "'mesh.0.material.tess_error_pixels' must be finite");
    expectInputError("displacement-plane --set mesh.0.shape=cube",
                     "'mesh.0': technique 'displacement' displaces the exact built-in plane");
    // tess_error_bound is read for a height image only (a file, or texture spectral's field):
    // on a built-in function it would do nothing.
    expectInputError("displacement-plane --set material.tess_error_pixels=1 "
                     "--set material.tess_error_bound=samples",
                     "'mesh.0': material.tess_error_bound does nothing here");
}

// Fur (issue 21): a shell count outside 1..256, a negative length, a shell named alone that
// is not there.
TEST_F(CliErrors, FurBadInput) {
    expectInputError("fur-sphere --set mesh.1.material.shells=0",
                     "'mesh.1.material.shells' must be between 1 and 256");
    expectInputError("fur-sphere --set mesh.1.material.shells=257",
                     "'mesh.1.material.shells' must be between 1 and 256");
    expectInputError("fur-sphere --set mesh.1.material.fur_length=-0.1",
                     "'mesh.1.material.fur_length' must be between 0 and 10");
    expectInputError("fur-sphere --set mesh.1.material.fur_single_shell=40",
                     "material.fur_single_shell 40 names no shell");
}

// parallax_silhouette marches the shell of the built-in sphere, cylinder or torus only, and only
// the marching methods take it.
TEST_F(CliErrors, ParallaxSilhouetteBadInput) {
    expectInputError("parallax-silhouette --set mesh.2.shape=cube",
                     "'mesh.2': technique 'relief': parallax_silhouette = \"exact\" marches the "
                     "shell of the built-in sphere, cylinder or torus");
    expectInputError("parallax-compare --set mesh.4.material.parallax_silhouette=exact",
                     "'mesh.4': technique 'relief': parallax_silhouette");
    expectInputError("parallax-compare --set mesh.0.material.parallax_silhouette=exact",
                     "'mesh.0.material.parallax_silhouette' is not a parameter of technique "
                     "'parallax'");
}

// A FIFO where a texture should be is refused at once (it used to block the decoder forever).
TEST_F(CliErrors, FifoAsTexture) {
    const fs::path fifo = dir / "pipe.png";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    expectInputError("quad --set material.texture=" + fifo.string(), "not a regular file");
}

// Every input path is checked before it is opened: an OBJ that is a FIFO, a device or a folder
// (the scene file itself too) is one line, not a hang or unbounded memory.
TEST_F(CliErrors, NonRegularInputFiles) {
    const fs::path fifo = dir / "pipe.obj";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    for (const std::string& obj : {fifo.string(), std::string("/dev/zero"), dir.string()}) {
        const fs::path scene = write("obj.toml", "[[mesh]]\nfile = \"" + obj + "\"\n");
        expectInputError(scene.string(), obj + ": is");
    }
    expectInputError("/dev/zero", "/dev/zero: is not a regular file");
}

// --width and --height stand for output.width and output.height, but an error names the option
// typed, not the --set it becomes (the scene's range is checked on the command line too).
TEST_F(CliErrors, SizeOptionsNameTheOptionTyped) {
    for (const char* option : {"--width", "--height"})
        for (const char* value : {"100000", "16385", "99999999999"}) {
            const std::string args = std::string("quad ") + option + " " + value;
            expectInputError(args, std::string(option) + ": must be between 1 and 16384, got " +
                                       value);
            const CliRun r = runTexelRender(args + " -o " + out.string());
            EXPECT_EQ(r.stderrText.find("--set"), std::string::npos) << r.stderrText;
            EXPECT_EQ(r.stderrText.find("output."), std::string::npos) << r.stderrText;
        }
    // A --set of the same key keeps naming the --set.
    expectInputError("quad --set output.width=100000",
                     "--set output.width=100000: 'output.width' must be between 1 and 16384");
}

// The OBJ's text is checked before tinyobjloader reads it (which takes nan as 0).
TEST_F(CliErrors, NonFiniteObjVertex) {
    write("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
    const fs::path scene = write("nan.toml", "[[mesh]]\nfile = \"nan.obj\"\n");
    expectInputError(scene.string(), "nan.obj: line 2: 'v' value 'nan' is not a finite number");
}

// Options that used to be dropped without a word are input errors naming the option.
TEST_F(CliErrors, OptionsAreNeverSilentlyIgnored) {
    expectInputError("quad --width 0", "--width: must be between 1 and 16384, got 0");
    expectInputError("quad --height 00", "--height: must be between 1 and 16384, got 00");
    expectInputError("quad --technique ''", "--technique");
    const fs::path empty = write("empty.toml", "[camera]\nfov = 40\n");
    expectInputError(empty.string() + " --set material.bogus=1",
                     "--set material.bogus=1: the scene has no meshes");
}

// Whatever the input holds, the error is one line: control characters in values, keys and
// paths are escaped; a --set value that is not UTF-8 is refused naming the option.
TEST_F(CliErrors, ErrorTextIsOneLineWhateverTheInput) {
    expectInputError("quad --set \"$(printf 'camera.fov=a\\nb\\rc')\"", "camera.fov=a\\nb\\rc");
    expectInputError("quad --set \"$(printf 'camera.f\\tov=1')\"", "camera.f\\tov");
    expectInputError("\"$(printf '" + dir.string() + "/new\\nline.toml')\"", "new\\nline.toml");
    expectInputError("quad --set \"$(printf 'name=\\377')\"", "--set");
    expectInputError("quad --technique \"$(printf 'x\\033[31m')\"",
                     "unknown technique '\"x\\x1b[31m");
}

TEST_F(CliErrors, EvenShadowKernel) {
    expectInputError("default --set light.0.shadow_pcf=2", "'light.0.shadow_pcf'");
}

TEST_F(CliErrors, UnknownOption) {
    expectInputError("--no-such-option", "--no-such-option");
}

TEST_F(CliErrors, BadOverride) {
    expectInputError("quad --set camera.fov=abc", "camera.fov");
}

TEST_F(CliErrors, UnsupportedOutputFormat) {
    const CliRun r = runTexelRender("quad -o " + (dir / "out.jpg").string());
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(lineCount(r.stderrText), 1u) << r.stderrText;
    EXPECT_FALSE(fs::exists(dir / "out.jpg"));
}

TEST_F(CliErrors, MissingTexture) {
    expectInputError(sceneWithTexture(dir / "absent.png").string(), "absent.png");
}

TEST_F(CliErrors, CorruptPng) {
    // A valid PNG signature followed by garbage: the decoder must fail cleanly.
    const fs::path png =
        write("corrupt.png", std::string("\x89PNG\r\n\x1a\n", 8) + std::string(200, 'x'));
    expectInputError(sceneWithTexture(png).string(), "corrupt.png");
}

TEST_F(CliErrors, TextureLargerThanDeviceLimit) {
    // 16385 x 1 exceeds lavapipe's (and most GPUs') maxImageDimension2D of 16384.
    const fs::path big = dir / "wide.png";
    texel::saveImage(
        big, texel::ImageData::make(16385, 1, 4, texel::PixelType::U8, texel::ColorSpace::SRGB));
    expectInputError(sceneWithTexture(big).string(), "exceeds the device limit");
}

// What a scene asks of one device allocation is checked before the device works (exit 2 naming
// the key), not found as "out of memory" in vkBindImageMemory: four shadowed point lights at
// 8192 are 24 layers of 256 MiB, over lavapipe's 2 GiB maxMemoryAllocationSize.
TEST_F(CliErrors, ShadowMapsOverTheDeviceAllocationLimit) {
    std::string text = "[[mesh]]\nshape = \"sphere\"\n[output]\nwidth = 64\nheight = 64\n";
    for (int i = 0; i < 4; ++i)
        text += "[[light]]\ntype = \"point\"\nposition = [" + std::to_string(i) +
                ", 3, 0]\nshadow = true\nshadow_map_size = 8192\n";
    expectInputError(write("shadows.toml", text).string(),
                     "'light.0.shadow_map_size': the shadow maps (24 layers of 8192x8192 D32)");
}

// An image's upload is planned from its header: the relief quadtree of a 16384 x 8192 height
// is an RGBA32F max-mip chain of 2.7 GiB, over the 2 GiB limit (it was exit 1, naming no file).
TEST_F(CliErrors, ReliefQuadtreeOverTheDeviceAllocationLimit) {
    const fs::path height = dir / "height.png";
    texel::saveImage(height, texel::ImageData::make(16384, 8192, 1, texel::PixelType::U8,
                                                    texel::ColorSpace::Linear));
    expectInputError("quad --width 64 --height 64 --technique relief --set "
                     "material.relief_accel=quadtree --set material.height=" +
                         height.string(),
                     "'mesh.0.material.relief_accel' = quadtree: its RGBA32F max-mip quadtree of "
                     "the height of 16384x8192 (height.png) would be one allocation of 2731 MiB");
}

// A solid height baked at upload (height = "solid" in relief) is planned from its
// height_resolution (ParamDecl: 16..16384, so 16384 passes it and the device's 16384-texel side):
// 16384^2 RGBA32F with its mip chain is 5.3 GiB, over the 2 GiB allocation limit.
TEST_F(CliErrors, BakedHeightOverTheDeviceAllocationLimit) {
    const std::string relief = "quad --width 64 --height 64 --technique relief --set "
                               "material.texture=fbm --set material.solid_space=uv --set "
                               "material.height=solid --set material.height_resolution=";
    expectInputError(relief + "16384",
                     "'mesh.0.material.height_resolution': the baked solid height of "
                     "16384x16384 (RGBA32F with its mip chain) would be one allocation of "
                     "5462 MiB");
    expectInputError(relief + "16385", "'mesh.0.material.height_resolution'");
}

// Issue 25's crash: 10,000 decals covering a sphere, whose detail polygons passed the device's
// 2 GiB allocation limit and crashed in llvmpipe. Refused with the decal that passes the budget
// (README, "Input limits"), before any of it reaches the device.
TEST_F(CliErrors, TenThousandDecalsAreRefusedNotACrash) {
    std::string text = "[[mesh]]\nshape = \"sphere\"\n[output]\nwidth = 64\nheight = 64\n";
    for (int i = 0; i < 10000; ++i)
        text += "[[decal]]\nmesh = 0\nsize = [3, 3]\ndepth = 3\npattern = \"solid\"\n"
                "outline = \"quad\"\n";
    expectInputError(write("decals.toml", text).string(), "budget of 1024 MiB of detail polygons");
}

// The parallax family's work is planned from the scene: relief with every step count at its
// largest on a 16384^2 frame would take 141 G height-field samples (minutes of lavapipe).
// Refused before the device is made, naming the keys and the budget.
TEST_F(CliErrors, ParallaxStepsOverTheBudgetAreRefusedBeforeTheDevice) {
    expectInputError("quad --technique relief --width 16384 --height 16384 --set "
                     "material.parallax_steps=256 --set material.relief_refine=16",
                     "'mesh.0.material.parallax_steps' 256 with relief_refine 16 at 16384x16384 "
                     "can take 73014444032 height-field samples per frame, over texel's budget "
                     "of 17179869184");
}

TEST_F(CliErrors, GoodRenderWritesFileWithNoValidationMessages) {
    // --validate exits 1 if the layer (with synchronization validation) said anything.
    const CliRun r = runTexelRender("default --validate --width 96 --height 64 -o " + out.string());
    EXPECT_EQ(r.exitCode, 0) << r.stderrText;
    EXPECT_EQ(texel::test::texelMessages(r.stderrText), "") << r.stderrText;
    EXPECT_TRUE(fs::exists(out));
}

// A PNG of quad is drawn straight into the display format (no tonemap pass); an EXR keeps the
// HDR target, its tonemap pass and the HDR read-back.
TEST_F(CliErrors, TimingsListEveryPass) {
    const auto timings = [&](const fs::path& output) {
        const std::string command = std::string(TEXEL_RENDER_EXE) +
                                    " quad --timings --width 64 --height 64 -o " + output.string() +
                                    " 2>/dev/null";
        FILE* pipe = popen(command.c_str(), "r");
        std::string text;
        std::array<char, 512> buf;
        while (size_t n = fread(buf.data(), 1, buf.size(), pipe))
            text.append(buf.data(), n);
        EXPECT_EQ(pclose(pipe), 0);
        std::printf("%s", text.c_str());
        EXPECT_NE(text.find(" ms"), std::string::npos);
        return text;
    };
    const std::string png = timings(out);
    for (const char* pass : {"forward", "readback display", "total"})
        EXPECT_NE(png.find(pass), std::string::npos) << "no timing line for " << pass;
    EXPECT_EQ(png.find("tonemap"), std::string::npos) << "direct display has no tonemap pass";
    fs::path exr = out;
    exr.replace_extension(".exr");
    const std::string hdr = timings(exr);
    for (const char* pass : {"forward", "tonemap", "readback hdr", "total"})
        EXPECT_NE(hdr.find(pass), std::string::npos) << "no timing line for " << pass;
}

} // namespace
