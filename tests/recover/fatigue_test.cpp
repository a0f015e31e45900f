// placeholder: filled by the fatigue work
#include <gtest/gtest.h>
