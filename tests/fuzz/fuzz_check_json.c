/* libFuzzer harness: any byte string as a JSON document for pt_check_json,
 * which dispatches on "type" to every component constructor. The seed corpus
 * is every valid and malformed document in the repository. Any crash, leak,
 * sanitizer report or NaN in a description is a bug. */
#define _GNU_SOURCE /* memmem */
#include <ctype.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <powertrain.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* "nan" or "inf" standing alone (a printed non-finite number), not inside a
 * word such as a terrain called "harnand", nor inside a quoted name (the
 * file's own text: "a inf b" is a name, campaign finding of issue 20), nor
 * when the input itself holds the word (a file name such as "x.j)nan" is
 * described unquoted: second campaign, seeds/study_vehicle_named_nan.json). */
static int has_nonfinite_number(const char *s, const uint8_t *input, size_t size)
{
    static const char *const words[] = {"nan", "inf"};
    for (int w = 0; w < 2; ++w) {
        if (memmem(input, size, words[w], 3)) continue;
        for (const char *p = strstr(s, words[w]); p; p = strstr(p + 1, words[w])) {
            int quotes = 0;
            for (const char *q = s; q < p; ++q) quotes += *q == '"';
            int before = p > s && isalpha((unsigned char)p[-1]);
            int after = isalpha((unsigned char)p[3]);
            if (!before && !after && quotes % 2 == 0) return 1;
        }
    }
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char line[1024];
    size_t needed = 0;
    pt_status s = pt_check_json(line, sizeof line, &needed, (const char *)data, size);
    if (s == PT_OK) {
        if (has_nonfinite_number(line, data, size)) abort(); /* descriptions never show NaN/Inf */
    } else if (pt_last_error()[0] == '\0') {
        abort(); /* every failure carries a message */
    }
    return 0;
}
