/* isa-probe LEVEL: exit 0 if this CPU runs x86-64 level LEVEL (2..4), 1 if
 * not. Built for baseline x86-64 (make build/isa-probe), so it runs anywhere. */
#include <stdlib.h>

#include "cell/isa_check.h"

int main(int argc, char **argv)
{
    int level = argc > 1 ? atoi(argv[1]) : 2;
    return cellrt_isa_supported(level) ? 0 : 1;
}
