/* The C ABI from C: version, ABI number, error state before any failure. */
#include "contour.h"

#include <stdio.h>
#include <string.h>

#define CHECK(cond)                                                  \
    do {                                                             \
        if (!(cond)) {                                               \
            fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
            return 1;                                                \
        }                                                            \
    } while (0)

int main(void)
{
    CHECK(ct_abi_version() == CT_ABI_VERSION);
    CHECK(ct_version() != NULL && strlen(ct_version()) >= 5);
    CHECK(ct_last_error() != NULL);
    CHECK(strcmp(ct_last_error(), "") == 0);
    CHECK(ct_last_error_code() == CT_OK);
    CHECK(strcmp(ct_status_name(CT_EINVAL), "invalid argument") == 0);
    CHECK(strcmp(ct_status_name(12345), "unknown status") == 0);
    CHECK(strcmp(ct_status_name(-12345), "unknown status") == 0);
    printf("1 passed, 0 failed\n");
    return 0;
}
