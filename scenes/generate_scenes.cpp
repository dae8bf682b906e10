// Scene generator (written by the foundation issue).
int main() { return 0; }
