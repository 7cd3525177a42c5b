# Included by ctest after the discovered tests (tests/CMakeLists.txt): the longest tests' seconds
# as their COST, so that ctest starts them first. Without the cost data of an earlier run (a
# fresh clone, as in CI) ctest starts tests in their order, and the longest ones, near the end
# of that order, ran alone at the end of the -j2 run: 95 s of the main suite's 897 s on
# 2026-12-24 (the whole run simulated from its per-test times: 802 s with these first). The
# numbers are that run's; the order is what matters.
set(texel_test_costs
    "Viewer.EveryBuiltInSceneReachesTheScreenAsTheOffscreenImage=220"
    "FilterIsotropic.TrilinearAgainstAnisotropicByFootprintRatio=200"
    "FilterIsotropic.WhereTheBoundFiresThePictureIsAsCloseAsAnisotropic=30"
    "DirectDisplay.EveryBuiltInSceneGivesTheTonemappedPngWithin1Of255=157"
    "Displacement.ClosedMeshesHaveNoCracksAtAnyLevel=78"
    "Fur.StrandChoicesArePipelineVariantsAndLengthsAreValues=38"
    "FilterPlane.RotatedFootprintsHurtSat=35"
    "ForwardVariants.SameAsUberShaderForEveryFilter=31"
    "ForwardVariants.SameAsUberShaderForEveryMapping=23"
    "EnvmapDistance.ErrorAgainstRayTracingShrinksWithDistanceAndWithDynamicOrCorrectedCubes=22"
    "DisplacementLevels.RangeBoundErrorFallsWithTessErrorPixels=20"
    "Fur.LevelOfDetailThinsShellsWithoutPopping=14"
    "Displacement.HeightImageKeepsTheSurfaceClosed=14"
    "ViewerPanel.AClickOnASliderChangesThePictureLikeSet=13"
    "LiveChanges.SolidTexturesChangeLive=12"
    "LiveChanges.AnImageIsUploadedAndDerivedImagesAreDerivedAgain=12"
    "EnvmapDynamic.LiveChangesMatchAFreshRenderer=11"
    "ViewerShaderReload.AnEditChangesTheFramesAndABrokenEditKeepsThePicture=11")
foreach(entry IN LISTS texel_test_costs)
    string(REPLACE "=" ";" pair "${entry}")
    list(GET pair 0 name)
    list(GET pair 1 seconds)
    # ctest passes over a name it does not know (checked with ctest 3.25).
    set_tests_properties("${name}" PROPERTIES COST "${seconds}")
endforeach()
