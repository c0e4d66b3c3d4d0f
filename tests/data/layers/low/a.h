// Low: includes nothing above it.
#pragma once
