// photonshoot command line (filled in by the foundation issue).
int main() { return 0; }
