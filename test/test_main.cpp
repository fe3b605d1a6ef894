// The test runner of the fuzzymorph unit tests (Boost.Test).
#define BOOST_TEST_MODULE fuzzymorph
#include <boost/test/unit_test.hpp>
