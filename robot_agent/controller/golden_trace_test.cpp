// placeholder until the replay body lands
#include <gtest/gtest.h>
