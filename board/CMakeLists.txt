# Real HAL back ends live here, one folder per board (see README.md). None is built yet.
