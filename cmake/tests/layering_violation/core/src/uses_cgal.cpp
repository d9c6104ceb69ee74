#include <CGAL/Gmpq.h>  // CGAL only in verify
