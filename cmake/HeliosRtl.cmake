# SPDX-License-Identifier: Apache-2.0
# The one registry of RTL tops and their parameter variants: each helios_core() call is one
# variant, and from it come its verilated model (MODEL), its lint run and its synthesis run.
#
#   helios_core(harris_core DIRS harris common MODEL Vharris_core)
#   helios_core(harris_core DIRS harris common MODEL Vharris_core_17x9 PARAMS WIDTH=17 HEIGHT=9)
#   helios_core(harris_core DIRS harris common PARAMS WIDTH=1024 HEIGHT=512 STRENGTH_EN=0)
#
# The top is rtl/<first dir>/<top>.v; every other module is found by file name in DIRS (one
# module per file). A variant with MODEL becomes the static library helios_model_<MODEL> (class
# <MODEL>, header <MODEL>.h), which a test links when it uses that model; every variant is linted
# (target lint); the variant with default parameters, and any with SYNTH, is synthesized
# (targets synth_xc7, synth_xc4v, synth_xc3s).

get_filename_component(HELIOS_ROOT "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
set(HELIOS_RTL_DIR "${HELIOS_ROOT}/rtl")
set(HELIOS_VLT "${HELIOS_ROOT}/rtl/lint.vlt")
set(HELIOS_LINT_DIR "${CMAKE_BINARY_DIR}/lint")
set(HELIOS_SYNTH_DIR "${CMAKE_BINARY_DIR}/synth")
set(HELIOS_SYNTH_QUICK rgb565_to_gray CACHE STRING
    "The variant make lint synthesizes (xc7) to check the resources report")
set(HELIOS_SYNTH_FAMILIES xc7 xc4v xc3s)
file(MAKE_DIRECTORY "${HELIOS_LINT_DIR}")

find_program(HELIOS_YOSYS yosys REQUIRED)
find_program(HELIOS_IVERILOG iverilog REQUIRED)
find_program(HELIOS_VVP vvp REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)

# HELIOS_COVERAGE=ON (make coverage, a build directory of its own): every model is verilated with
# line and toggle coverage, and each Sim writes its counts when it ends (tb/harness, sim.hpp).
option(HELIOS_COVERAGE "Verilator line and toggle coverage in every model" OFF)
set(HELIOS_VERILATOR_COVERAGE_ARGS "")
set(HELIOS_VM_COVERAGE 0)
if(HELIOS_COVERAGE)
    set(HELIOS_VERILATOR_COVERAGE_ARGS --coverage-line --coverage-toggle)
    set(HELIOS_VM_COVERAGE 1)
endif()

# The Verilator runtime, compiled once: verilate() would add it to every model's library, and
# two models in one executable would then carry it twice.
add_library(helios_verilator_rt STATIC
    ${VERILATOR_ROOT}/include/verilated.cpp
    ${VERILATOR_ROOT}/include/verilated_cov.cpp
    ${VERILATOR_ROOT}/include/verilated_fst_c.cpp
    ${VERILATOR_ROOT}/include/verilated_threads.cpp)
target_include_directories(helios_verilator_rt SYSTEM PUBLIC
    ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)
target_compile_definitions(helios_verilator_rt PRIVATE
    VM_COVERAGE=${HELIOS_VM_COVERAGE} VM_SC=0 VM_TRACE=1 VM_TRACE_VCD=0 VM_TRACE_FST=1)
if(HELIOS_COVERAGE)
    target_compile_definitions(helios_verilator_rt PUBLIC HELIOS_COVERAGE=1)
endif()
target_compile_options(helios_verilator_rt PRIVATE -w)
# Verilator's runtime is known to trip UBSan's alignment check while tracing; under
# HELIOS_SANITIZE that one check is off for the runtime, nothing else (the models, below, are
# not instrumented).
if(HELIOS_SANITIZE)
  target_compile_options(helios_verilator_rt PRIVATE -fno-sanitize=alignment)
endif()
target_link_libraries(helios_verilator_rt PUBLIC ZLIB::ZLIB Threads::Threads)

# Collected by helios_core() and turned into commands and targets by helios_rtl_targets().
set_property(GLOBAL PROPERTY HELIOS_CORE_VARIANTS "")

function(helios_core top)
    cmake_parse_arguments(HC "SYNTH" "MODEL" "DIRS;PARAMS" ${ARGN})
    list(GET HC_DIRS 0 top_dir)
    set(src "${HELIOS_RTL_DIR}/${top_dir}/${top}.v")
    if(NOT EXISTS "${src}")
        message(FATAL_ERROR "helios_core: ${src} does not exist")
    endif()
    set(libs "")
    foreach(d ${HC_DIRS})
        list(APPEND libs -y ${HELIOS_RTL_DIR}/${d})
    endforeach()
    set(gparams "")
    foreach(p ${HC_PARAMS})
        list(APPEND gparams "-G${p}")
    endforeach()

    # Lint and synthesis commands are made by helios_rtl_targets(), in rtl/: a custom command's
    # output is only visible to targets of the directory that declares it.
    string(REPLACE ";" "," dirs_csv "${HC_DIRS}")
    string(REPLACE ";" "," params_csv "${HC_PARAMS}")
    set(synth 0)
    if(NOT HC_PARAMS OR HC_SYNTH)
        set(synth 1)
    endif()
    set_property(GLOBAL APPEND PROPERTY HELIOS_CORE_VARIANTS "${top}|${dirs_csv}|${params_csv}|${synth}")

    if(HC_MODEL)
        set(lib helios_model_${HC_MODEL})
        add_library(${lib} STATIC)
        verilate(${lib}
            PREFIX ${HC_MODEL}
            TOP_MODULE ${top}
            TRACE_FST
            SOURCES ${src}
            VERILATOR_ARGS -Wall -Wno-fatal --x-assign unique --x-initial unique -O3 ${HELIOS_VLT}
                           ${libs} ${gparams} ${HELIOS_VERILATOR_COVERAGE_ARGS}
            OPT_FAST -O2
            DIRECTORY ${CMAKE_BINARY_DIR}/verilated/${HC_MODEL})
        # The runtime comes from helios_verilator_rt instead.
        get_target_property(model_sources ${lib} SOURCES)
        list(FILTER model_sources EXCLUDE REGEX "^${VERILATOR_ROOT}/include/")
        set_property(TARGET ${lib} PROPERTY SOURCES ${model_sources})
        target_compile_options(${lib} PRIVATE -Wno-unused-parameter -Wno-unused-variable
                                              -Wno-sign-compare)
        target_link_libraries(${lib} PUBLIC helios_verilator_rt)
        # make sanitize checks the C++ written here (software, golden models, harness, tools)
        # and the Verilator runtime; a model's C++ is Verilator's translation of the RTL, whose
        # own checks are the simulations, so it is compiled without the sanitizers and without
        # debug information (it is most of the build and of the run time).
        if(HELIOS_SANITIZE)
            target_compile_options(${lib} PRIVATE -fno-sanitize=all -g0)
        endif()
    endif()
endfunction()

# After every area has registered its cores: one lint command per variant, one synthesis command
# per synthesized variant and family, and the lint, synth_xc7, synth_xc4v and synth_xc3s targets.
function(helios_rtl_targets)
    get_property(variants GLOBAL PROPERTY HELIOS_CORE_VARIANTS)
    set(stamps "")
    set(names "")
    string(REPLACE ";" "," families_csv "${HELIOS_SYNTH_FAMILIES}")
    set(manifest "families|${families_csv}\n")
    foreach(family ${HELIOS_SYNTH_FAMILIES})
        set(stats_${family} "")
    endforeach()
    foreach(v ${variants})
        string(REPLACE "|" ";" f "${v}")
        list(GET f 0 top)
        list(GET f 1 dirs_csv)
        list(GET f 2 params_csv)
        list(GET f 3 synth)
        string(REPLACE "," ";" dirs "${dirs_csv}")
        string(REPLACE "," ";" params "${params_csv}")
        list(GET dirs 0 top_dir)
        set(src "${HELIOS_RTL_DIR}/${top_dir}/${top}.v")
        set(libs "")
        set(deps "${HELIOS_VLT}")
        foreach(d ${dirs})
            list(APPEND libs -y ${HELIOS_RTL_DIR}/${d})
            file(GLOB dir_sources CONFIGURE_DEPENDS ${HELIOS_RTL_DIR}/${d}/*.v
                 ${HELIOS_RTL_DIR}/${d}/*.vh)
            list(APPEND deps ${dir_sources})
        endforeach()
        set(gparams "")
        foreach(p ${params})
            list(APPEND gparams "-G${p}")
        endforeach()
        if(params)
            string(REPLACE "=" "" pname "${params_csv}")
            set(name "${top}.${pname}")
        else()
            set(name "${top}")
        endif()

        # Verilator -Wall, every warning an error (waivers live in rtl/lint.vlt).
        set(stamp "${HELIOS_LINT_DIR}/${name}.verilator.ok")
        add_custom_command(OUTPUT "${stamp}"
            COMMAND verilator --lint-only -Wall ${HELIOS_VLT} ${libs} --top-module ${top}
                    ${gparams} ${src}
            COMMAND ${CMAKE_COMMAND} -E touch "${stamp}"
            DEPENDS ${deps}
            COMMENT "lint: verilator ${name}"
            VERBATIM)
        list(APPEND stamps "${stamp}")

        # Icarus Verilog in Verilog-2005 mode, warnings fatal: the RTL is plain Verilog, and its
        # parameter checks hold under Icarus too (vvp runs time 0, where a failing check stops
        # with a non-zero exit). Icarus gets every file of DIRS: its -y library search cannot
        # parse files that include a header before their module.
        set(ivsources "")
        set(ivincs "")
        set(ivparams "")
        foreach(d ${dirs})
            file(GLOB dir_v CONFIGURE_DEPENDS ${HELIOS_RTL_DIR}/${d}/*.v)
            list(APPEND ivsources ${dir_v})
            list(APPEND ivincs -I${HELIOS_RTL_DIR}/${d})
        endforeach()
        foreach(p ${params})
            list(APPEND ivparams "-P${top}.${p}")
        endforeach()
        set(ivstamp "${HELIOS_LINT_DIR}/${name}.icarus.ok")
        add_custom_command(OUTPUT "${ivstamp}"
            COMMAND ${HELIOS_ROOT}/scripts/icarus-lint "${HELIOS_LINT_DIR}/${name}.vvp"
                    ${HELIOS_IVERILOG} ${HELIOS_VVP} -s ${top} ${ivincs} ${ivparams} ${ivsources}
            COMMAND ${CMAKE_COMMAND} -E touch "${ivstamp}"
            DEPENDS ${deps} ${HELIOS_ROOT}/scripts/icarus-lint
            COMMENT "lint: iverilog ${name}"
            VERBATIM)
        list(APPEND stamps "${ivstamp}")

        # Yosys reads every variant the way synthesis does. The include path goes in
        # verilog_defaults so that the modules hierarchy -libdir loads find helios_formats.vh too.
        # A parameter set goes through chparam on the top read with -defer: read without it, the
        # top is elaborated with its defaults and hierarchy would rename the re-derived one, so
        # -top would not find it.
        set(ydirs "")
        set(incs "")
        foreach(d ${dirs})
            string(APPEND ydirs " -libdir ${HELIOS_RTL_DIR}/${d}")
            string(APPEND incs " -I${HELIOS_RTL_DIR}/${d}")
        endforeach()
        set(chparams "")
        set(defer "")
        foreach(p ${params})
            string(REPLACE "=" " " pv "${p}")
            string(APPEND chparams " -set ${pv}")
        endforeach()
        if(chparams)
            set(chparams "; chparam${chparams} ${top}")
            set(defer " -defer")
        endif()

        # Lint's Yosys check: no latch inferred anywhere in the elaborated design. proc turns
        # every incompletely assigned combinational signal into a $dlatch cell, so this finds
        # what synth_xilinx would map to LDCE/LDPE, in seconds rather than the minutes a full
        # synthesis of the top takes (that stays in make synth, which also rejects them).
        set(lstamp "${HELIOS_LINT_DIR}/${name}.latch.ok")
        add_custom_command(OUTPUT "${lstamp}"
            COMMAND ${HELIOS_YOSYS} -q -l "${HELIOS_LINT_DIR}/${name}.latch.log" -p
                    "verilog_defaults -add${incs}; read_verilog${defer} ${src}${chparams}; hierarchy -check -top ${top}${ydirs}; proc; flatten; select -assert-none t:$dlatch t:$adlatch t:$dlatchsr t:$_DLATCH_*"
            COMMAND ${CMAKE_COMMAND} -E touch "${lstamp}"
            DEPENDS ${deps}
            COMMENT "lint: yosys latch check ${name}"
            VERBATIM)
        list(APPEND stamps "${lstamp}")

        # Yosys synth_xilinx (make synth): a latch left after it is an LDCE/LDPE primitive, and
        # none is allowed, nor is any cell left unmapped (an internal $ cell). Besides the stat
        # table: the same as JSON, the multipliers left when DSP mapping starts (<name>.mul.json;
        # constant products have become adders by then), and the longest path through
        # combinational cells of the mapped netlist (<name>.ltp; flip-flops, block RAMs and I/O
        # buffers end a path).
        if(synth)
            foreach(family ${HELIOS_SYNTH_FAMILIES})
                set(out "${HELIOS_SYNTH_DIR}/${family}")
                file(MAKE_DIRECTORY "${out}")
                set(stat "${out}/${name}.stat")
                set(sx "synth_xilinx -flatten -family ${family} -top ${top}")
                add_custom_command(OUTPUT "${stat}" "${out}/${name}.json" "${out}/${name}.mul.json"
                                          "${out}/${name}.ltp"
                    COMMAND ${HELIOS_YOSYS} -q -l "${out}/${name}.log" -p
                        "verilog_defaults -add${incs}; read_verilog${defer} ${src}${chparams}; hierarchy -check -top ${top}${ydirs}; ${sx} -run begin:map_dsp; tee -q -o ${out}/${name}.mul.json stat -json; ${sx} -run map_dsp:; select -assert-none t:LDCE t:LDPE t:$_DLATCH_*; select -assert-none t:$*; tee -q -o ${stat} stat; tee -q -o ${out}/${name}.json stat -json; select -set seq t:FD* t:RAMB* t:IBUF t:OBUF t:BUFG; tee -q -o ${out}/${name}.ltp ltp w:* t:* @seq %d %u"
                    DEPENDS ${deps}
                    COMMENT "synth: yosys ${family} ${name}"
                    VERBATIM)
                list(APPEND stats_${family} "${stat}")
            endforeach()
            list(APPEND names "${name}")
            string(APPEND manifest "${name}|${top}|${params_csv}\n")
        endif()
    endforeach()

    # What host/reports reads back: one line per synthesized variant (name|top|params). Copied
    # only when it changes, so a reconfigure does not make the reports stale.
    file(WRITE "${HELIOS_SYNTH_DIR}/manifest.txt.new" "${manifest}")
    configure_file("${HELIOS_SYNTH_DIR}/manifest.txt.new" "${HELIOS_SYNTH_DIR}/manifest.txt"
                   COPYONLY)

    # Every RTL file carries the house header and holds one module, named after the file.
    set(style_stamp "${HELIOS_LINT_DIR}/style.ok")
    file(GLOB_RECURSE rtl_files CONFIGURE_DEPENDS ${HELIOS_RTL_DIR}/*.v ${HELIOS_RTL_DIR}/*.vh)
    add_custom_command(OUTPUT "${style_stamp}"
        COMMAND ${HELIOS_ROOT}/scripts/rtl-style ${rtl_files}
        COMMAND ${CMAKE_COMMAND} -E touch "${style_stamp}"
        DEPENDS ${rtl_files} ${HELIOS_ROOT}/scripts/rtl-style
        COMMENT "lint: RTL file headers"
        VERBATIM)
    add_custom_target(lint DEPENDS ${stamps} "${style_stamp}")
    # make lint's check that the resources report is generated, parses and renders: one small
    # core on xc7 (HELIOS_SYNTH_QUICK, seconds), not the whole list (the top takes tens of
    # minutes); make synth runs them all.
    list(FIND names "${HELIOS_SYNTH_QUICK}" quick)
    if(quick LESS 0)
        message(FATAL_ERROR "HELIOS_SYNTH_QUICK '${HELIOS_SYNTH_QUICK}' is not a synthesized variant")
    endif()
    file(WRITE "${HELIOS_SYNTH_DIR}/manifest-quick.txt.new"
         "families|xc7\n${HELIOS_SYNTH_QUICK}|${HELIOS_SYNTH_QUICK}|\n")
    configure_file("${HELIOS_SYNTH_DIR}/manifest-quick.txt.new"
                   "${HELIOS_SYNTH_DIR}/manifest-quick.txt" COPYONLY)
    add_custom_target(synth_quick DEPENDS "${HELIOS_SYNTH_DIR}/xc7/${HELIOS_SYNTH_QUICK}.stat")
    foreach(family ${HELIOS_SYNTH_FAMILIES})
        add_custom_target(synth_${family}
            COMMAND ${HELIOS_ROOT}/scripts/synth-report ${family} ${HELIOS_SYNTH_DIR}/${family}
                    ${names}
            DEPENDS ${stats_${family}}
            VERBATIM)
    endforeach()
endfunction()
