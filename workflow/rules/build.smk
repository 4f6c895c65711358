# Build the C++ tools with CMake + Ninja; every simulation and analysis depends on them.
#
# When does this rerun? Only when a tool's binary is missing or one of its C++ sources
# (PACKSIM_SOURCES, PACKSTAT_SOURCES in common.smk) is newer than it: a second `snakemake`
# with nothing changed does nothing. Snakemake removes a rule's outputs before running it, so
# a rebuild always relinks, and the new binary then makes that tool's outputs out of date, as
# make would. The two rules are independent jobs of the same invocation (an edit of engine/
# and analysis/ rebuilds both before anything they make is redone); they share build/, so
# each holds build/.build.lock (flock) while cmake and ninja run. After changing only build
# settings (CMakeLists.txt, compiler), force it: snakemake -R build_packsim build_packstat.
BUILD_COMMAND = ("(mkdir -p build && flock build/.build.lock sh -c"
                 " 'cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release && ninja -C build {target}')"
                 " > {{log}} 2>&1")


rule build_packsim:
    input:
        sources=PACKSIM_SOURCES,
    output:
        "build/engine/packsim",
    log:
        f"{LOGS}/build/packsim.log",
    conda:
        "../envs/build.yaml"
    shell:
        BUILD_COMMAND.format(target="packsim")


rule build_packstat:
    input:
        sources=PACKSTAT_SOURCES,
    output:
        "build/analysis/packstat",
    log:
        f"{LOGS}/build/packstat.log",
    conda:
        "../envs/build.yaml"
    shell:
        BUILD_COMMAND.format(target="packstat")
