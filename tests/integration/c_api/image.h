/* The C test's images (main.c), and how it hands one to charcoal: shared with the prelude of the
 * documentation's C blocks (tests/docs/doc_code_prelude_c.h), which quotes main.c. */
#ifndef CHARCOAL_TESTS_INTEGRATION_C_API_IMAGE_H
#define CHARCOAL_TESTS_INTEGRATION_C_API_IMAGE_H

#include <charcoal/charcoal_c.h>

typedef struct Image {
    VkImage image;
    VkImageView view;
    VkDeviceMemory memory;
    VkFormat format;
    VkImageUsageFlags usage;
} Image;

/* A G-buffer image the test filled with a clear. */
charcoal_input_image asInput(const Image* image);

#endif
