/*
 * libFuzzer target for the recovery file's loader (make fuzz): any bytes
 * load or are refused with a message naming the input; none crash or leak.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "../../src/game/recovery.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	static struct recovery r;
	char err[4400];

	if (!recovery_parse("fuzz.json", (const char *)data, size, &r, err,
	    sizeof err) && strncmp(err, "fuzz.json: ", 11) != 0)
		abort();
	return 0;
}
