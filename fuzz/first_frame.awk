# Which code a sanitizer report (stdin) faults in: "libhdf5", "yaml-cpp" or "ours", from the
# first stack frame that is not the sanitizer or fuzzer runtime, libc or libstdc++ (fuzz/run.sh).
# ASan's interceptors of libc functions (malloc, strdup, memcpy, ...) sit in the fuzz binary
# itself, so their frames name that binary though the fault is in their caller: they are
# skipped by name. (A libhdf5 overflow seen through H5MM_strdup -> strdup was once triaged
# "ours" and failed CI: tests/fuzz.)
/ERROR: |ALARM: |out-of-memory|deadly signal|runtime error/ { armed = 1 }
armed && /^ *#[0-9]+ / {
  if ($0 ~ /__sanitizer|__interceptor_|__asan|__ubsan|__lsan|fuzzer::|libc\.so|sysdeps\/| in __mem|libstdc\+\+|libgcc_s|libclang_rt|operator new/) next
  if ($0 ~ / in (malloc|calloc|realloc|free|abort|raise|strdup|strndup|strlen|strnlen|strcpy|strncpy|strcat|strncat|strcmp|strncmp|strchr|strrchr|strstr|memcpy|memmove|memset|memcmp|memchr|bcmp)[ (]/) next
  if ($0 ~ /libhdf5/) print "libhdf5"; else if ($0 ~ /libyaml-cpp/) print "yaml-cpp"; else print "ours"
  found = 1; exit
}
END { if (!found) print "ours" }
