find_package(doctest 2.4 REQUIRED)
include(doctest)

add_library(tyrelab_doctest_main OBJECT doctest_main.cpp)
target_link_libraries(tyrelab_doctest_main PUBLIC doctest::doctest)

# Test-only plugins live outside lib/tyrelab/plugins so users never see them.
set(TYRELAB_TEST_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/plugins)
function(tyrelab_test_plugin name source)
  set(TYRELAB_IN_TREE OFF)
  tyrelab_add_plugin(${name} SOURCES ${source})
  set_target_properties(tyrelab_${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${TYRELAB_TEST_PLUGIN_DIR})
endfunction()
tyrelab_test_plugin(echo plugins/EchoPlugin.cpp)
tyrelab_test_plugin(duplicate plugins/DuplicatePlugin.cpp)
tyrelab_test_plugin(future_abi plugins/FutureAbiPlugin.cpp)
tyrelab_test_plugin(rotary_spring plugins/RotarySpringPlugin.cpp)
tyrelab_test_plugin(tied_bar plugins/TiedBarPlugin.cpp)

# tyrelab_add_test(<name> SOURCES ... [LIBRARIES ...]): a doctest executable whose test
# cases are registered one by one with CTest.
function(tyrelab_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE tyrelab_doctest_main tyrelab_core ${ARG_LIBRARIES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    TYRELAB_TEST_PLUGIN_DIR="${TYRELAB_TEST_PLUGIN_DIR}"
    TYRELAB_EXECUTABLE="$<TARGET_FILE:tyrelab>"
    TYRELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  doctest_discover_tests(${name} TEST_PREFIX "${name}: " WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

tyrelab_add_test(test_core
  SOURCES core/test_parameters.cpp core/test_sweep.cpp core/test_csv.cpp core/test_plugins.cpp
          core/test_study.cpp core/test_cli.cpp
  LIBRARIES ${CMAKE_DL_LIBS})
add_dependencies(test_core tyrelab tyrelab_echo tyrelab_duplicate tyrelab_future_abi)

# A third party's view: install, build the example plugin against the installed package,
# load it. Needs the in-tree plugins built first (the installed tyrelab must find its own).
add_test(NAME "install: out-of-tree plugin builds against the installed tree and loads"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/out_of_tree_plugin.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/out-of-tree)

tyrelab_add_test(test_numerics
  SOURCES numerics/test_least_squares.cpp numerics/test_quadrature.cpp numerics/test_root_finding.cpp)
tyrelab_add_test(test_identify
  SOURCES identify/test_bekker_identification.cpp identify/test_shear_identification.cpp
  LIBRARIES tyrelab_identify_lib)
tyrelab_add_test(test_terramechanics
  SOURCES terramechanics/test_wong_reece.cpp terramechanics/test_wheel_analysis.cpp
  LIBRARIES tyrelab_terramechanics_lib)
add_dependencies(test_terramechanics tyrelab tyrelab_terramechanics tyrelab_identify tyrelab_terramechanics_soils)

add_test(NAME "schema: tyrelab schema is a valid JSON Schema accepting the examples and rejecting typos"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/core/check_schema.py $<TARGET_FILE:tyrelab> ${PROJECT_SOURCE_DIR}/examples)

# VTK XML output. The doctests check the layout and the refusals; vtk_samples writes sample
# datasets with the values it gave the writer (expected.json), and check_vtk_xml.py reads them
# back with meshio (python3-meshio), sharing no code with the writer. With ParaView installed
# (not a dependency), ParaView itself opens them too.
tyrelab_add_test(test_vtk SOURCES core/test_vtk_xml.cpp)
add_executable(tyrelab_vtk_samples core/vtk_samples.cpp)
target_link_libraries(tyrelab_vtk_samples PRIVATE tyrelab_core)
set(TYRELAB_VTK_SAMPLES ${CMAKE_CURRENT_BINARY_DIR}/vtk_samples)
add_test(NAME "vtk: write the sample datasets" COMMAND tyrelab_vtk_samples ${TYRELAB_VTK_SAMPLES})
set_tests_properties("vtk: write the sample datasets" PROPERTIES FIXTURES_SETUP vtk_samples)
add_test(NAME "vtk: meshio reads the .vtu files back bit for bit, offsets and .pvd check out"
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/core/check_vtk_xml.py ${TYRELAB_VTK_SAMPLES}/expected.json)
set_tests_properties("vtk: meshio reads the .vtu files back bit for bit, offsets and .pvd check out"
                     PROPERTIES FIXTURES_REQUIRED vtk_samples)
find_program(TYRELAB_PVPYTHON pvpython)
if(TYRELAB_PVPYTHON)
  add_test(NAME "vtk: ParaView opens the samples and the series as written"
           COMMAND ${TYRELAB_PVPYTHON} --force-offscreen-rendering ${CMAKE_CURRENT_SOURCE_DIR}/core/check_vtk_xml.py
                   --paraview ${TYRELAB_VTK_SAMPLES}/expected.json)
  set_tests_properties("vtk: ParaView opens the samples and the series as written"
                       PROPERTIES FIXTURES_REQUIRED vtk_samples)
endif()

tyrelab_add_test(test_materials
  SOURCES materials/test_solid_materials.cpp materials/test_material_point.cpp
  LIBRARIES tyrelab_solid_materials_lib)
add_dependencies(test_materials tyrelab tyrelab_materials tyrelab_material_point)

# Hexahedron formulations of the solid_elements plugin, driven directly (test materials of
# their own; the tangent checks also use the materials plugin's hyperelastic laws, whose
# tangents they exercise); the plugin itself is loaded once to check its registration.
# Tangent stiffness against differences of the internal force (TangentCheck.hpp), consistent
# mass, and the follower-pressure load stiffness of the core.
tyrelab_add_test(test_elements
  SOURCES elements/test_patch.cpp elements/test_objectivity.cpp elements/test_hourglass.cpp
          elements/test_mass_time_step.cpp elements/test_determinism.cpp
          elements/test_tangent.cpp elements/test_consistent_mass.cpp elements/test_pressure_stiffness.cpp
  LIBRARIES tyrelab_solid_elements_lib tyrelab_solid_materials_lib)
add_dependencies(test_elements tyrelab_solid_elements)

# The explicit engine, its mesh generators and static limits, through the CLI.
tyrelab_add_test(test_explicit
  SOURCES explicit/test_explicit_engine.cpp explicit/test_steps.cpp explicit/test_rigid_bodies.cpp
          explicit/test_static_convergence.cpp
          explicit/test_meshing.cpp explicit/test_rotations.cpp explicit/test_node_ties.cpp
          explicit/test_mesh_source_model.cpp
  LIBRARIES tyrelab_meshing_lib)
add_dependencies(test_explicit tyrelab tyrelab_explicit tyrelab_meshing tyrelab_materials tyrelab_solid_elements
                 tyrelab_contact tyrelab_rotary_spring tyrelab_tied_bar)

# Mesh import (plugin meshing): Gmsh MSH 4.1 files, hand-written and as Gmsh writes them
# (tests/meshing/data), and a run on an imported bar against the same bar generated.
tyrelab_add_test(test_meshing_import SOURCES meshing/test_gmsh.cpp meshing/test_gmsh_run.cpp
  LIBRARIES tyrelab_meshing_lib)
add_dependencies(test_meshing_import tyrelab tyrelab_explicit tyrelab_meshing tyrelab_materials tyrelab_solid_elements)

# CalculiX/Abaqus decks (plugin deck): the reader, the mesh source and the translation on their
# own; bad decks, closed forms and a hand-written equivalent through the CLI.
tyrelab_add_test(test_deck
  SOURCES deck/test_deck_reader.cpp deck/test_deck_mesh.cpp deck/test_deck_translation.cpp deck/test_deck_errors.cpp
          deck/test_deck_runs.cpp deck/test_deck_contact.cpp deck/test_deck_shells.cpp
  LIBRARIES tyrelab_deck_lib)
add_dependencies(test_deck tyrelab tyrelab_deck tyrelab_explicit tyrelab_meshing tyrelab_materials tyrelab_composite
                 tyrelab_solid_elements tyrelab_contact tyrelab_shell_elements)
# With CalculiX installed (calculix-ccx; not a dependency), the example deck against ccx itself.
find_program(TYRELAB_CCX ccx)
if(TYRELAB_CCX)
  add_test(NAME "deck: the example cantilever gives the tip displacements of CalculiX (ccx)"
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/deck/compare_ccx.py $<TARGET_FILE:tyrelab>
                   ${PROJECT_SOURCE_DIR}/examples/deck/cantilever.inp ${CMAKE_CURRENT_BINARY_DIR}/deck_ccx)
  add_test(NAME "deck: unstressed and pre-stressed *FREQUENCY give the modes of CalculiX (ccx)"
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/deck/compare_ccx_frequency.py $<TARGET_FILE:tyrelab>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/deck_ccx_frequency)
  add_test(NAME "deck: a block pressed on a rigid base by *CONTACT PAIR gives the reaction and shortening of CalculiX (ccx)"
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/deck/compare_ccx_contact.py $<TARGET_FILE:tyrelab>
                   ${PROJECT_SOURCE_DIR}/examples/deck/block_on_rigid_base.inp ${CMAKE_CURRENT_BINARY_DIR}/deck_ccx_contact)
  add_test(NAME "deck: a clamped S4R plate under *DLOAD P deflects as CalculiX's converged S4 plate (ccx)"
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/deck/compare_ccx_shell.py $<TARGET_FILE:tyrelab>
                   ${PROJECT_SOURCE_DIR}/examples/deck/clamped_plate_s4r.inp ${CMAKE_CURRENT_BINARY_DIR}/deck_ccx_shell)
endif()

# Cord-rubber plies (plugin composite): the micromechanics and the orthotropic law on their own,
# then composite.halpin_tsai, material.point and explicit.dynamics with the law through the CLI.
tyrelab_add_test(test_composite
  SOURCES composite/test_micromechanics.cpp composite/test_orthotropic_elastic.cpp composite/test_composite_cli.cpp
          composite/test_laminate.cpp
  LIBRARIES tyrelab_composite_lib)
add_dependencies(test_composite tyrelab tyrelab_composite tyrelab_material_point tyrelab_explicit tyrelab_meshing
                 tyrelab_solid_elements tyrelab_deck tyrelab_solid_shell)

# Contact (plugin contact): rigid analytic surfaces against closed forms through the CLI
# (rest, bounce, sliding, friction decay, moving belt, drum and cleat, time step, restart, bad
# input); mesh surfaces (two blocks pressed together, a collision, a rigid body's faces); the
# surfaces, the penalty/friction law and the bucket search on their own.
tyrelab_add_test(test_contact
  SOURCES contact/test_rigid_surface.cpp contact/test_mesh_contact.cpp contact/test_surfaces.cpp
  LIBRARIES tyrelab_contact_lib)
add_dependencies(test_contact tyrelab tyrelab_explicit tyrelab_meshing tyrelab_materials tyrelab_solid_elements tyrelab_contact)

# Sparse assembly, factorisations, the generalised eigensolver and Newton (library
# tyrelab_sparse, core/sparse): closed forms (bar spectra, spring chains) and dense references.
tyrelab_add_test(test_sparse
  SOURCES numerics/test_sparse_assembly.cpp numerics/test_sparse_factor.cpp numerics/test_generalized_eigen.cpp
          numerics/test_newton.cpp numerics/test_spectra_crosscheck.cpp
  LIBRARIES tyrelab_sparse SuiteSparse::cholmod)

# Implicit analyses of explicit.dynamics models: eigen extraction (frequency steps) against
# closed-form spectra, and static steps by Newton against closed forms and dynamic relaxation.
tyrelab_add_test(test_implicit SOURCES implicit/test_modes.cpp implicit/test_static_newton.cpp)
add_dependencies(test_implicit tyrelab tyrelab_explicit tyrelab_meshing tyrelab_materials tyrelab_solid_elements tyrelab_contact)

# Soil laws and the soil library (plugin soil_materials): soil_and_foam and drucker_prager at one
# material point through the batch interface (loading curve, K_u unloading, cutoff, triaxial
# failure against closed forms, Mohr-Coulomb strength and dilatancy, objectivity, tangents), the
# library soils against the soil.md table, material.point and explicit.dynamics runs through the CLI.
tyrelab_add_test(test_soil_materials
  SOURCES soil_materials/test_soil_and_foam.cpp soil_materials/test_drucker_prager.cpp soil_materials/test_soil_library.cpp
          soil_materials/test_soil_cli.cpp
  LIBRARIES tyrelab_soil_materials_lib)
add_dependencies(test_soil_materials tyrelab tyrelab_soil_materials tyrelab_material_point tyrelab_explicit
                 tyrelab_meshing tyrelab_solid_elements)

# Contact verification (plugin contact): Hertz line contact on a graded Gmsh mesh (half-width,
# peak pressure, force balance, pressure and status fields), a ring rolling on a plane (effective
# rolling radius between loaded and free radius, sign change of F_x), initial penetrations of
# mesh contacts, empty and unknown surfaces.
tyrelab_add_test(test_contact_verification
  SOURCES contact/test_hertz.cpp contact/test_rolling.cpp contact/test_contact_checks.cpp)
add_dependencies(test_contact_verification tyrelab tyrelab_explicit tyrelab_meshing tyrelab_materials tyrelab_solid_elements
                 tyrelab_contact tyrelab_deck)

# Solid-shell (plugin solid_shell): patch tests on distorted plates, large rotation, threads, time
# step and energy on the kernel; thin cantilever, sandwich, rubber layer, node-order repair and
# bad input through the CLI.
tyrelab_add_test(test_solid_shell
  SOURCES solid_shell/test_solid_shell_patch.cpp solid_shell/test_solid_shell_bending.cpp solid_shell/test_solid_shell_rubber.cpp
          solid_shell/test_solid_shell_input.cpp solid_shell/test_solid_shell_time_step.cpp
  LIBRARIES tyrelab_solid_shell_lib)
add_dependencies(test_solid_shell tyrelab tyrelab_explicit tyrelab_meshing tyrelab_materials tyrelab_solid_elements
                 tyrelab_solid_shell tyrelab_deck)

# SPH (plugin sph, plugins/particles/sph) and the Tait fluid (plugin fluid): kernels, lattice and
# neighbour lists on their own; the fluid law at single points; runs through the CLI against
# closed forms (hydrostatics, P-wave speed, friction, weight) and the dam-break experiment of
# Koshizuka & Oka (1996); determinism; bad input.
tyrelab_add_test(test_sph
  SOURCES sph/test_kernels.cpp sph/test_sph_numerics.cpp sph/test_tait_fluid.cpp sph/test_sph_runs.cpp
  LIBRARIES tyrelab_sph_lib tyrelab_fluid_lib)
add_dependencies(test_sph tyrelab tyrelab_sph tyrelab_fluid tyrelab_materials tyrelab_soil_materials)

# Virtual soil laboratory (plugin soil, plugins/analyses/soil): confined compression against the
# input loading curve, plate sinkage against Boussinesq's rigid punch, shear box against the
# Drucker-Prager simple-shear strength, the identification chain, bad input; all through the CLI.
tyrelab_add_test(test_soil_tests
  SOURCES soil_tests/test_confined_compression.cpp soil_tests/test_plate_sinkage.cpp soil_tests/test_shear_box.cpp
          soil_tests/test_soil_identify.cpp soil_tests/test_block_eigen.cpp)
add_dependencies(test_soil_tests tyrelab tyrelab_soil tyrelab_explicit tyrelab_meshing tyrelab_materials
                 tyrelab_solid_elements tyrelab_soil_materials tyrelab_contact tyrelab_identify tyrelab_sph)

# SPH rigid bodies driven by a load (plugin sph): a free plate settling on a column under its
# applied force, a free plate falling in vacuum, bad input; through the CLI.
tyrelab_add_test(test_sph_rigid
  SOURCES sph/test_sph_rigid_motion.cpp)
add_dependencies(test_sph_rigid tyrelab tyrelab_sph tyrelab_fluid tyrelab_materials)

# Shells (plugin shell_elements, plugins/elements/shell) and the Quad4 mesh sources: patch
# tests, rigid rotation and the layered section against classical laminate theory on the
# kernel; plates, cantilever, cylinder, laminated and sandwich strips and energy with the tests'
# own small explicit driver (ShellLab.hpp); bad input.
tyrelab_add_test(test_shell
  SOURCES shell/test_shell_kernel.cpp shell/test_shell_plates.cpp shell/test_shell_sections.cpp shell/test_shell_runs.cpp
  LIBRARIES tyrelab_shell_elements_lib tyrelab_meshing_lib tyrelab_solid_materials_lib tyrelab_composite_lib)
target_include_directories(test_shell PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/shell)
add_dependencies(test_shell tyrelab tyrelab_explicit tyrelab_meshing tyrelab_materials tyrelab_composite
                 tyrelab_shell_elements tyrelab_contact)

# The tyre generator and its tests (plugin tyre): size codes, mesh counts, a closed mesh, masses.
tyrelab_add_test(test_tyre SOURCES tyre/test_tyre_generator.cpp tyre/test_tyre_runs.cpp LIBRARIES tyrelab_tyre_lib)
add_dependencies(test_tyre tyrelab tyrelab_tyre tyrelab_materials tyrelab_composite tyrelab_solid_elements
                 tyrelab_solid_shell tyrelab_shell_elements tyrelab_explicit tyrelab_contact)
