/* scripts/report-owner, which make fuzz and scripts/mutation-run rely on to
 * tell a crash in our code (a failure) from one in Assimp or another
 * library (which the sandboxed importer must contain): fed reports in the
 * shapes gcc's and clang's sanitizers and libFuzzer print. */
#include <criterion/criterion.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "tests/tmpdir.h"

/* What scripts/report-owner prints for a log holding text. */
static void owner_is(const char *text, const char *want)
{
    char dir[64], log[128], cmd[256];
    tmpdir_make(dir, sizeof dir, "tools");
    tmpdir_path(log, sizeof log, dir, "report.log");
    FILE *f = fopen(log, "w");
    cr_assert_not_null(f);
    fputs(text, f);
    fclose(f);
    snprintf(cmd, sizeof cmd, "scripts/report-owner %s", log);
    FILE *p = popen(cmd, "r");
    cr_assert_not_null(p);
    char got[64] = {0};
    cr_assert_not_null(fgets(got, sizeof got, p));
    cr_assert_eq(pclose(p), 0);
    got[strcspn(got, "\n")] = '\0';
    cr_assert_str_eq(got, want, "for:\n%s", text);
    tmpdir_remove(dir);
}

Test(tools, report_owner_tells_ours_from_third_party)
{
    /* A heap overflow in our build (gcc, symbolised). */
    owner_is("==1==ERROR: AddressSanitizer: heap-buffer-overflow on address 0x6\n"
             "    #0 0x55b8 in grid_pack tracers/grid/grid_build.c:118\n"
             "    #1 0x55b8 in grid_build tracers/grid/grid_build.c:380\n",
             "ours");
    /* A wild read inside Assimp's post-processing, reached from our loader. */
    owner_is("==1==ERROR: AddressSanitizer: BUS on unknown address\n"
             "    #0 0x7f81 (/lib/x86_64-linux-gnu/libassimp.so.5+0x1fcdd7)\n"
             "    #1 0x7f81 in Assimp::BaseProcess::ExecuteOnScene(Assimp::Importer*) "
             "(/lib/x86_64-linux-gnu/libassimp.so.5+0x18cf4e)\n"
             "    #4 0x5609 in load scenes/mesh.c:793\n",
             "third-party");
    /* A leak: the allocator's frame (clang's, inside the fuzz binary) is
     * skipped, the allocation is Assimp's. */
    owner_is("==1==ERROR: LeakSanitizer: detected memory leaks\n"
             "    #0 0x55cf in operator new[](unsigned long) "
             "(/work/main/build/fuzz/fuzz-mesh+0x2095cd)\n"
             "    #1 0x7fd0 (/lib/x86_64-linux-gnu/libassimp.so.5+0x1c1ddd)\n",
             "third-party");
    owner_is("    #0 0x4 in __interceptor_memcpy (/usr/lib/libasan.so.8+0x1)\n"
             "    #1 0x5 in malloc (/usr/lib/libasan.so.8+0x2)\n"
             "    #2 0x7 in img_read_rgba8_memory harness/img_oiio.cpp:412\n",
             "ours");
    /* A frame of one of our binaries without a file name is ours. */
    owner_is("    #0 0x5 (/work/main/build/asan/rtbench+0x1234)\n", "ours");
    owner_is("    #0 0x7f (/lib/x86_64-linux-gnu/libOpenImageIO.so.2.4+0x1)\n", "third-party");
    owner_is("no stack here\n", "none");
}
