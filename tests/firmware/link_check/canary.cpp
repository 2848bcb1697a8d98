// A library that (wrongly) depends on host_sim: the link-closure check must flag it.
int link_check_canary() { return 0; }
