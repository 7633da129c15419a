from bisail.cli import main

main()
