#include <contour.h>
#include <stdio.h>
#include <string.h>

int main(void)
{
    if (ct_abi_version() != CT_ABI_VERSION) {
        fprintf(stderr, "ABI mismatch: header %d, library %d\n", CT_ABI_VERSION, ct_abi_version());
        return 1;
    }
    if (strcmp(ct_last_error(), "") != 0) return 1;
    printf("contour %s abi %d\n", ct_version(), ct_abi_version());
    return 0;
}
