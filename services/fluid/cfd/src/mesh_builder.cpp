#include "cfd/mesh.hpp"
