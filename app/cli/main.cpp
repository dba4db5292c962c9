// `pathlab`: headless command line. Commands are added in Commands*.cpp.
int main() { return 0; }
