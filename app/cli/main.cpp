#include <cstdio>

int main()
{
    std::puts("dexplan-cli " DEXPLAN_VERSION);
    return 0;
}
