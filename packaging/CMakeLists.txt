# Install rules, desktop integration and CPack (issue 7).
