// Linked against the whole cpt_firmware archive and nothing else of the project: if it links,
// no firmware object needs a host_sim (or board) symbol. It has nothing to do at run time.
int main() { return 0; }
