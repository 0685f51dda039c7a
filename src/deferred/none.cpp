// Nothing is deferred (-DAIRET_DEFER_LIBRARIES=OFF): the real libraries are linked.
