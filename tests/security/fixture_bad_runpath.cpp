// Fixture: a library linked with RUNPATH "/usr/lib::lib" (an empty and a relative entry); check_runpath.sh
// must reject it.
int pathlabFixtureBadRunpath()
{
    return 1;
}
