# Build the C++ tools with CMake + Ninja; every simulation and analysis depends on them.
#
# When does this rerun? Only when a tool's binary is missing or one of its C++ sources
# (tool_sources) is newer than it: a second `snakemake` with nothing changed does nothing.
# Snakemake removes a rule's outputs before running it, so a rebuild always relinks, and the
# new binary then makes that tool's outputs out of date, as make would. packstat is built
# after packsim (ancient input: only the order, never packsim's age, matters) so that two
# ninja processes never share build/. After changing only build settings (CMakeLists.txt,
# compiler), force it: snakemake -R build_packsim build_packstat.


rule build_packsim:
    input:
        sources=tool_sources("engine"),
    output:
        "build/engine/packsim",
    log:
        f"{LOGS}/build/packsim.log",
    conda:
        "../envs/build.yaml"
    shell:
        "(cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release"
        " && ninja -C build packsim) > {log} 2>&1"


rule build_packstat:
    input:
        sources=tool_sources("analysis"),
        after=packstat_build_order(),
    output:
        "build/analysis/packstat",
    log:
        f"{LOGS}/build/packstat.log",
    conda:
        "../envs/build.yaml"
    shell:
        "(cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release"
        " && ninja -C build packstat) > {log} 2>&1"
