/* libFuzzer harness: any byte string as a JSON document for pt_check_json,
 * which dispatches on "type" to every component constructor. The seed corpus
 * is every valid and malformed document in the repository. Any crash, leak,
 * sanitizer report or NaN in a description is a bug. */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <powertrain.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char line[1024];
    size_t needed = 0;
    pt_status s = pt_check_json(line, sizeof line, &needed, (const char *)data, size);
    if (s == PT_OK) {
        if (strstr(line, "nan") || strstr(line, "inf")) abort(); /* descriptions never show NaN/Inf */
    } else if (pt_last_error()[0] == '\0') {
        abort(); /* every failure carries a message */
    }
    return 0;
}
